// import (internal): turns placed points and faces into a Mesh — drops degenerate triangles,
// computes smooth normals and splits points that need more than one normal.
#pragma once

#include "import/import.h"

#include <cstdint>
#include <string>
#include <unordered_set>
#include <vector>

namespace rs::import {

struct SourceFace {
    uint32_t v[3]; // indices into MeshSource::points, already in output winding
    uint32_t surface;
    bool smooth;     // TDDD: Phong on; ignored by the smoothing-group rule
    uint32_t groups; // 3DS smoothing-group bits
};

enum class SmoothingRule {
    // A point's normal for a face averages the faces reached around the point across edges that
    // are not sharp (TDDD EFLG; docs/objects.md, "Normals").
    SharpEdges,
    // ... averages the faces at the point that share a smoothing-group bit; group 0 is flat (3DS).
    SmoothingGroups,
};

struct MeshSource {
    std::string name;
    std::vector<glm::dvec3> points; // placed
    std::vector<SourceFace> faces;
    std::unordered_set<uint64_t> sharpEdges; // edgeKey(a, b) of every sharp edge
};

inline uint64_t edgeKey(uint32_t a, uint32_t b) {
    if (a > b) std::swap(a, b);
    return (uint64_t(a) << 32) | b;
}

// Zero area, measured as the sine of the angle at the first point, below what a float can hold;
// also repeated or non-finite points.
bool isDegenerate(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c);

Mesh buildMesh(const MeshSource& source, SmoothingRule rule);

// For formats that give their own normals (NFF): vertices are appended as they come.
class MeshAssembler {
  public:
    explicit MeshAssembler(std::string name) { mesh_.name = std::move(name); }
    uint32_t addVertex(const glm::dvec3& position, const glm::dvec3& normal);
    // Leaves out (and counts) a degenerate triangle.
    void addTriangle(uint32_t a, uint32_t b, uint32_t c, uint32_t surface, bool smooth);
    const std::vector<glm::dvec3>& positions() const { return positions_; }
    bool empty() const { return mesh_.triangles.empty() && mesh_.degenerateDropped == 0; }
    Mesh finish();

  private:
    Mesh mesh_;
    std::vector<glm::dvec3> positions_;
    bool anySmooth_ = false;
};

} // namespace rs::import
