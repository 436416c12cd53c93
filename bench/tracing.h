// bench: the rays both tracers get, what they report per ray, and the Embree 3 baseline.
#pragma once

#include "schema/scene_generated.h"

#include <cstdint>
#include <span>
#include <vector>

namespace rs::bench {

struct RayRecord {
    float origin[3];
    float direction[3]; // unit length
    float tMax;
};

// kind as render::PrimitiveKind: 0 none, 1 plane, 2 sphere, 3 triangle.
struct HitRecord {
    uint32_t kind = 0;
    uint32_t index = 0;
    float t = 0.0f;
};

struct TraceTimes {
    double build = 0.0;   // seconds
    double primary = 0.0; // seconds for all primary rays, best pass
    double shadow = 0.0;
    uint64_t bytes = 0; // acceleration structure and the copies it keeps
};

// Builds an Embree scene from `scene` (triangles share the file's index array in place,
// vertices are copied into Embree's padded buffer, spheres become sphere points; planes are
// tested beside it as in rsrun) and traces the rays `passes` times on `threads` threads.
TraceTimes traceEmbree(const fb::Scene& scene, std::span<const RayRecord> primary,
                       std::span<const RayRecord> shadow, unsigned threads, bool highQuality,
                       int passes, std::vector<HitRecord>& hits, std::vector<uint8_t>& blocked);

} // namespace rs::bench
