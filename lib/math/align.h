// math: RayStorm's rotation conventions, shared by every stage that turns an ALIGN vector
// (Euler angles in degrees) into a rotation (docs/animation.md, "Rotations (ALIGN)").
//
// RayStorm writes points as row vectors (p' = p·M). Here everything is column-vector glm
// (p' = M * p); alignRotation(a) is the column form of RayStorm's R(a) = Rx(a.x)·Ry(a.y)·Rz(a.z):
// rotate about world x first, then y, then z, with the elementary senses that section gives
// (Ry turns the opposite way to the usual right-handed Ry).
//
// How the stages use it (the same section): texture and brush axes are the world axes rotated
// forward, x̂ = R·e_x, so texture space is t = Rᵀ·(w − POS); loaded objects are rotated by the
// inverse, world = Rᵀ·object + POS.
#pragma once

#include <cmath>
#include <glm/glm.hpp>

namespace rs {

// Column-vector matrices that do to coordinates what the doc's elementary rotations do.
inline glm::dmat3 rotationX(double degrees) {
    double r = glm::radians(degrees), c = std::cos(r), s = std::sin(r);
    // y' = y c − z s, z' = y s + z c. glm matrices are indexed [column][row].
    glm::dmat3 m(1.0);
    m[1][1] = c, m[2][1] = -s;
    m[1][2] = s, m[2][2] = c;
    return m;
}

inline glm::dmat3 rotationY(double degrees) {
    double r = glm::radians(degrees), c = std::cos(r), s = std::sin(r);
    // x' = x c − z s, z' = x s + z c.
    glm::dmat3 m(1.0);
    m[0][0] = c, m[2][0] = -s;
    m[0][2] = s, m[2][2] = c;
    return m;
}

inline glm::dmat3 rotationZ(double degrees) {
    double r = glm::radians(degrees), c = std::cos(r), s = std::sin(r);
    // x' = x c − y s, y' = x s + y c.
    glm::dmat3 m(1.0);
    m[0][0] = c, m[1][0] = -s;
    m[0][1] = s, m[1][1] = c;
    return m;
}

// R(a): x rotation applied first, then y, then z.
inline glm::dmat3 alignRotation(const glm::dvec3& degrees) {
    return rotationZ(degrees.z) * rotationY(degrees.y) * rotationX(degrees.x);
}

} // namespace rs
