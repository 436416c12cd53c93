// schema: what the packed fields of scene.fbs mean, for every stage that writes or reads them
// (the writer, the file's checks, rsdump's readers, the renderer, the benchmarks). FlatBuffers
// has no constants, so the bit layouts the schema's comments describe are written once here.
#pragma once

#include <cstdint>

namespace rs::fb {

// Triangle.surface_flags: bits 0..30 the surface index, bit 31 set when the triangle is Phong
// shaded with its group's per-vertex normals.
inline constexpr uint32_t kTriangleSmooth = 0x80000000u;
inline constexpr uint32_t kTriangleSurfaceMask = 0x7FFFFFFFu;

inline constexpr uint32_t triangleFlags(uint32_t surface, bool smooth) {
    return (surface & kTriangleSurfaceMask) | (smooth ? kTriangleSmooth : 0u);
}
inline constexpr uint32_t triangleSurface(uint32_t flags) {
    return flags & kTriangleSurfaceMask;
}
inline constexpr bool triangleSmooth(uint32_t flags) {
    return (flags & kTriangleSmooth) != 0;
}

} // namespace rs::fb
