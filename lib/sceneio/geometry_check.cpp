#include "octree/octree.h"
#include "sceneio/geometry_io.h"
#include "schema/encoding.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace rs::sceneio::detail {

namespace {

bool finite(const fb::Vec3* v) {
    return v && std::isfinite(v->x()) && std::isfinite(v->y()) && std::isfinite(v->z());
}
bool finite(float f) {
    return std::isfinite(f);
}
template <class T> size_t sizeOf(const flatbuffers::Vector<T>* v) {
    return v ? v->size() : 0;
}

// Whether every float of a vector of Vec3 is finite, in one pass the compiler vectorises.
bool allFinite(const flatbuffers::Vector<const fb::Vec3*>* v) {
    if (!v || v->size() == 0) return true;
    const uint8_t* p = v->Data();
    size_t floats = size_t{v->size()} * 3;
    uint32_t bad = 0;
    for (size_t i = 0; i < floats; ++i) {
        uint32_t bits;
        std::memcpy(&bits, p + 4 * i, 4);
        bad |= (bits & 0x7F800000u) == 0x7F800000u;
    }
    return bad == 0;
}

size_t firstNotFinite(const flatbuffers::Vector<const fb::Vec3*>* v) {
    for (size_t i = 0; i < v->size(); ++i)
        if (!finite(v->Get(static_cast<flatbuffers::uoffset_t>(i)))) return i;
    return v->size();
}

float component(const fb::Vec3& v, int axis) {
    return axis == 0 ? v.x() : axis == 1 ? v.y() : v.z();
}

// Cell bounds beyond this could overflow lo + hi when cells are split.
constexpr float kMaxCoordinate = 1e30f;

void checkOctree(Checker& check, const fb::Octree& o, const std::string& where) {
    if (!check(sizeOf(o.cells()) >= 1, where + " octree has no root")) return;
    const fb::Vec3 *lo = o.bounds_min(), *hi = o.bounds_max();
    bool boundsOk = finite(lo) && finite(hi);
    for (int a = 0; boundsOk && a < 3; ++a) {
        float l = component(*lo, a), h = component(*hi, a);
        boundsOk = l <= h && std::abs(l) <= kMaxCoordinate && std::abs(h) <= kMaxCoordinate;
    }
    check(boundsOk, where + " octree bounds are not finite, inverted or too large");
    // The content box, where stored, lies inside the root cube; the walk clips rays to it.
    const fb::Vec3 *contentLo = o.content_min(), *contentHi = o.content_max();
    if (boundsOk && (contentLo || contentHi)) {
        bool contentOk = finite(contentLo) && finite(contentHi);
        for (int a = 0; contentOk && a < 3; ++a)
            contentOk = component(*lo, a) <= component(*contentLo, a) &&
                        component(*contentLo, a) <= component(*contentHi, a) &&
                        component(*contentHi, a) <= component(*hi, a);
        check(contentOk, where + " octree content box is not finite, inverted or outside the "
                                 "octree bounds");
    }
    // Cells and references are not read here: the walk checks every child block, depth,
    // reference range and reference as it meets them (render/geometry.cpp, childrenInRange),
    // so a corrupt octree cannot make it read out of bounds, loop or overflow its stack, and
    // opening a million-triangle scene does not read the 20 MB of its octree.
}

} // namespace

void checkGroup(Checker& check, const fb::Group& g, size_t surfaces, const std::string& where) {
    size_t vertices = sizeOf(g.vertices()), normals = sizeOf(g.normals());
    if (g.spheres())
        for (size_t i = 0; i < g.spheres()->size(); ++i) {
            const fb::Sphere* s = g.spheres()->Get(static_cast<flatbuffers::uoffset_t>(i));
            bool ok = finite(&s->center()) && finite(s->radius()) && s->radius() > 0;
            if (!ok || s->surface() >= surfaces) {
                std::string at = where + " sphere " + std::to_string(i);
                check(ok, at + " has a bad centre or radius");
                check(s->surface() < surfaces, at + " names surface " +
                                                   std::to_string(s->surface()) + " of " +
                                                   std::to_string(surfaces));
                return;
            }
        }
    if (!allFinite(g.vertices())) {
        check(false,
              where + " vertex " + std::to_string(firstNotFinite(g.vertices())) + " is not finite");
        return;
    }
    if (!allFinite(g.normals())) {
        check(false,
              where + " normal " + std::to_string(firstNotFinite(g.normals())) + " is not finite");
        return;
    }
    if (!check(normals == 0 || normals == vertices, where + " has " + std::to_string(normals) +
                                                        " normals for " + std::to_string(vertices) +
                                                        " vertices"))
        return;
    size_t triangles = sizeOf(g.triangles());
    if (triangles > 0) {
        const auto* t = reinterpret_cast<const fb::Triangle*>(g.triangles()->Data());
        uint32_t topVertex = 0, topSurface = 0, smooth = 0;
        for (size_t i = 0; i < triangles; ++i) {
            topVertex = std::max({topVertex, t[i].v0(), t[i].v1(), t[i].v2()});
            topSurface = std::max(topSurface, fb::triangleSurface(t[i].surface_flags()));
            smooth |= fb::triangleSmooth(t[i].surface_flags());
        }
        bool smoothOk = !smooth || normals == vertices;
        if (topVertex >= vertices || topSurface >= surfaces || !smoothOk) {
            for (size_t i = 0; i < triangles; ++i) {
                std::string at = where + " triangle " + std::to_string(i);
                bool inRange = t[i].v0() < vertices && t[i].v1() < vertices && t[i].v2() < vertices;
                bool surfaceOk = fb::triangleSurface(t[i].surface_flags()) < surfaces;
                bool normalsOk = !fb::triangleSmooth(t[i].surface_flags()) || normals == vertices;
                if (!check(inRange, at + " has a vertex index out of range") ||
                    !check(surfaceOk, at + " names a surface out of range") ||
                    !check(normalsOk, at + " is smooth but the group has no normals"))
                    return;
            }
        }
    }
    const fb::Octree& o = *g.octree();
    if (!o.built()) return;
    checkOctree(check, o, where);
}

} // namespace rs::sceneio::detail
