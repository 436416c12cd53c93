// import (internal): splits a planar polygon into triangles.
#pragma once

#include <array>
#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

namespace rs::import {

// Newell's normal of a polygon: its direction is the side the vertices turn counter-clockwise
// around, its length twice the area; zero for a degenerate polygon.
glm::dvec3 polygonNormal(const std::vector<glm::dvec3>& points);

// Triangles (indices into `points`) covering a simple planar polygon, each turning the same way
// as the polygon. Convex polygons are fanned; concave ones are cut by ear clipping, up to
// kMaxEarClipPoints points (beyond that they are fanned and `fanned` is set). Self-intersecting
// or degenerate input still yields n − 2 triangles, some of them degenerate. The bound keeps a
// hostile polygon from costing the n³ ear clipping can take (a gear face of the SPD has 144).
inline constexpr size_t kMaxEarClipPoints = 512;
std::vector<std::array<uint32_t, 3>> triangulate(const std::vector<glm::dvec3>& points,
                                                 const glm::dvec3& normal, bool* fanned = nullptr);

} // namespace rs::import
