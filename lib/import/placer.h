// import (internal): the LOADOBJ placement (docs/objects.md, "Placement"), shared by every
// importer.
#pragma once

#include "import/import.h"
#include "math/align.h"

#include <cmath>

namespace rs::import {

// Applies POS/ALIGN/SCALE about a pivot: world = s ⊙ (Rᵀ·(x − F)) + s ⊙ F + p. The pivot is the
// first TDDD POSI; the other formats use the origin, which makes it s ⊙ (Rᵀ·x) + p.
class Placer {
  public:
    Placer(const Placement& placement, const glm::dvec3& pivot = glm::dvec3(0.0))
        : rt_(glm::transpose(alignRotation(placement.alignDegrees))), scale_(placement.scale),
          pos_(placement.pos), pivot_(pivot) {
        const glm::dvec3& s = scale_;
        // The cofactor of diag(s) is det·diag(s)⁻¹; it keeps normals usable when a SCALE
        // component is 0, and the sign of det keeps their sense when SCALE mirrors.
        cofactor_ = glm::dvec3(s.y * s.z, s.x * s.z, s.x * s.y);
        double det = s.x * s.y * s.z;
        if (det < 0) cofactor_ = -cofactor_;
    }

    glm::dvec3 point(const glm::dvec3& x) const {
        return scale_ * (rt_ * (x - pivot_)) + scale_ * pivot_ + pos_;
    }
    // Axis directions: rotated with the geometry, not scaled (sizes carry the lengths).
    glm::dvec3 direction(const glm::dvec3& d) const { return rt_ * d; }
    glm::dvec3 normal(const glm::dvec3& n) const {
        glm::dvec3 m = cofactor_ * (rt_ * n);
        double len = glm::length(m);
        return len > 0 ? m / len : glm::dvec3(0.0);
    }
    const glm::dvec3& scale() const { return scale_; }

  private:
    glm::dmat3 rt_;
    glm::dvec3 scale_, pos_, pivot_, cofactor_;
};

// Every importer keeps float outputs finite; a file value that overflows a float is an error.
inline bool finiteAsFloat(double v) {
    return std::isfinite(v) && std::fabs(v) <= 3.4028234663852886e38;
}
inline bool finiteAsFloat(const glm::dvec3& v) {
    return finiteAsFloat(v.x) && finiteAsFloat(v.y) && finiteAsFloat(v.z);
}

} // namespace rs::import
