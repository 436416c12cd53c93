// math: every tolerance the stages share, in one place, each with what it bounds. The compiler
// (builder, importers, lowering), the scene file's checks and the renderer read them from here,
// so that one question (is this triangle degenerate? is this colour zero?) has one answer.
#pragma once

#include <cfloat>
#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

namespace rs::tolerance {

// RayStorm's engine-wide epsilon: a colour channel, Phong or translucency exponent,
// translucency, fall-off distance, fog length or surface fog length at most this counts as
// zero. The original compares against it everywhere; so do we, and rsc's surface traits too.
inline constexpr float kZero = 1e-6f;

// A reflected direction that a Phong normal mirrored below the geometric surface is lifted to
// at least this cosine above it, so that the reflected ray leaves the surface.
inline constexpr float kReflectionLift = 1e-6f;

// Two directions whose cross product of unit vectors is shorter than this are parallel (the
// camera's view direction and up vector): the frame they span has no usable right vector.
inline constexpr double kParallelSine = 1e-6;

// A triangle is degenerate when the cross product of two of its edges is at most this times the
// product of their lengths: the sine of its angle is below float resolution, so it has no
// normal a float can hold (TRIANGLE drops it with a warning, LOADOBJ skips it).
inline constexpr double kDegenerateSine = 1e-7;

inline bool degenerateTriangle(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
    glm::dvec3 ab = b - a, ac = c - a;
    double lab = glm::length(ab), lac = glm::length(ac), lbc = glm::length(c - b);
    double area = glm::length(glm::cross(ab, ac));
    if (!(area < DBL_MAX) || !(lab < DBL_MAX) || !(lac < DBL_MAX)) return true; // NaN, ∞
    if (lab == 0 || lac == 0 || lbc == 0) return true;
    return area <= kDegenerateSine * lab * lac;
}

// The rounding of a hit point: planes and spheres project it onto the surface in double and
// round once to float (half an ulp per coordinate), triangles interpolate their corners in float
// (three roundings of terms at most the corners' size). A bound of this many float epsilons of
// the magnitudes involved holds with room to spare (lib/render/geometry.cpp says which).
inline constexpr float kPointRounding = 4.0f * FLT_EPSILON;

// A secondary ray starts this many times its hit point's rounding bound off the surface, on the
// side it leaves towards: past the point's own error, the float addition of the offset (half an
// ulp more) and the error of the intersection test that meets the surface again. Being a bound
// on the hit point's own rounding, not on the coordinates' magnitude, the offset stays far
// below the size of the objects wherever float can tell them apart (docs/accuracy.md).
inline constexpr float kSpawnFactor = 4.0f;

// Shadow rays towards a disk light test only what lies in the cone from the point to the disk
// (render's shadowSubset); a primitive stays in when it is within this fraction of every
// magnitude involved of the cone, which covers the float rounding of the rays' origins,
// directions and disk points many times.
inline constexpr double kConeMargin = 1e-5;

// The octree walk halves cell intervals, (t0 + t1) / 2, rounding once per level. Each axis
// interval is widened by this fraction of the root's largest |t| on that axis: more than the
// (kMaxDepth + 3) ulps the root's slab test and the halvings can cost, so a cell the ray touches
// is never skipped (the idea of Ize 2013, for the parametric walk of Revelles et al. 2000).
inline constexpr float kWalkWiden = 0x1p-18f;

// A ray direction component of zero has no reciprocal; this stands in for it (with its sign),
// so that every plane crossing is finite and halving never meets ∞ − ∞.
inline constexpr float kMaxInverse = 1e30f;

// The octree builder counts a primitive within this fraction (2^-20) of the scene's size or
// magnitude of a cell as touching it: more than the ray-triangle test's rounding, a few ulps.
inline constexpr int kCellMarginExponent = -20;

// RayStorm widens a bounding extent thinner than this by as much on each side.
inline constexpr float kThinExtent = 1e-3f;

} // namespace rs::tolerance
