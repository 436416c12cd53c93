#include "render/geometry.h"

#include "octree/octree.h"
#include "schema/encoding.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <glm/geometric.hpp>
#include <optional>
#include <utility>

#if defined(__SSE2__)
#include <emmintrin.h>
#include <xmmintrin.h>
#define RS_GEOMETRY_SSE2 1
// The same kernels compiled for AVX2 in a region of their own (GCC's target pragma) and chosen
// at run time, so the default build still runs on any x86-64.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#include <immintrin.h>
#define RS_GEOMETRY_AVX2 1
#endif
#endif

namespace rs::render {

namespace {

using tolerance::kMaxInverse;
using tolerance::kWalkWiden;
// At most seven siblings wait per level (the nearest child is walked at once).
constexpr int kStackSize = 7 * octree::kMaxDepth + 1;

// SSE's maxps/minps: the second operand wins when either is NaN, so a crossing that overflowed
// (∞ − ∞ in a huge scene) never narrows an interval. The scalar path uses the same rule.
inline float maxps(float a, float b) {
    return a > b ? a : b;
}
inline float minps(float a, float b) {
    return a < b ? a : b;
}

// For each direction-sign mask s (bit a: the ray runs towards −a) and each set of children,
// the same set renumbered in front-to-back order: bit k stands for child k ^ s.
constexpr std::array<std::array<uint8_t, 256>, 8> kFrontToBack = [] {
    std::array<std::array<uint8_t, 256>, 8> t{};
    for (uint32_t s = 0; s < 8; ++s)
        for (uint32_t m = 0; m < 256; ++m) {
            uint32_t k = 0;
            for (uint32_t c = 0; c < 8; ++c)
                if (m & (1u << c)) k |= 1u << (c ^ s);
            t[s][m] = static_cast<uint8_t>(k);
        }
    return t;
}();

inline int highestBit(uint32_t m) {
    return 31 ^ __builtin_clz(m); // one bsr
}

} // namespace

// Per-ray constants, computed once per ray: the inverse direction and sign mask for the
// cells, and the shear of the watertight triangle test (the dominant axis becomes z). A scene
// of planes and spheres without an octree needs neither (`full` false leaves them unset).
struct RayData {
    float origin[3];
    float direction[3];
    float inv[3];
    uint32_t signMask = 0;
    int kx, ky, kz;
    float sx, sy, sz;
#ifdef RS_GEOMETRY_SSE2
    __m128 origin4, inv4;
#endif

    RayData(const Ray& ray, bool full) {
        for (int a = 0; a < 3; ++a) {
            origin[a] = ray.origin[a];
            // A denormal component would overflow 1/d to ∞ while the ray still crosses planes;
            // flushing it (and −0) to +0 keeps sign and reciprocal consistent. Every test of
            // this ray, brute force too, sees the flushed direction.
            float d = ray.direction[a];
            direction[a] = std::fabs(d) < FLT_MIN ? 0.0f : d;
        }
        if (full) complete();
    }

  private:
    void complete() {
        for (int a = 0; a < 3; ++a) {
            float reciprocal = 1.0f / direction[a];
            inv[a] = std::fabs(reciprocal) <= kMaxInverse ? reciprocal
                     : direction[a] < 0.0f                ? -kMaxInverse
                                                          : kMaxInverse;
            if (direction[a] < 0.0f) signMask |= 1u << a;
        }
        float ax = std::fabs(direction[0]), ay = std::fabs(direction[1]),
              az = std::fabs(direction[2]);
        kz = ax > ay ? (ax > az ? 0 : 2) : (ay > az ? 1 : 2);
        // Woop et al. swap kx and ky for a negative d[kz] to keep the winding; the test here is
        // two-sided and the swap would only negate u, v, w and det exactly, so it is left out.
        kx = (kz + 1) % 3;
        ky = (kx + 1) % 3;
        sx = direction[kx] / direction[kz];
        sy = direction[ky] / direction[kz];
        sz = 1.0f / direction[kz];
#ifdef RS_GEOMETRY_SSE2
        origin4 = _mm_setr_ps(origin[0], origin[1], origin[2], 0.0f);
        inv4 = _mm_setr_ps(inv[0], inv[1], inv[2], 0.0f);
#endif
    }
};

// The best hit so far. `key` orders primitives (planes, then group by group its spheres and
// triangles) so that equal distances resolve to the first in file order whatever the order of
// the search.
struct Nearest {
    explicit Nearest(float tMax) : t(tMax) {}
    float t;
    uint64_t key = 0; // no primitive has key 0 and t < the initial tMax, so ties with it lose
    bool found = false;
    Hit hit;

    bool better(float candidate, uint64_t candidateKey) const {
        return candidate < t || (candidate == t && candidateKey < key);
    }
    void take(float candidate, uint64_t candidateKey, PrimitiveId id, float b1, float b2) {
        t = candidate;
        key = candidateKey;
        found = true;
        hit = {candidate, id, b1, b2};
    }
    // Any-hit queries: a hit at `candidate` on a surface that blocks light (`opaque`) or may let
    // it through. True when it ends the query; one that may let light through is remembered in
    // `found` (the segment is filtered, not clear).
    bool meets(float candidate, bool opaque) {
        if (!(candidate < t)) return false;
        if (opaque) return true;
        found = true;
        return false;
    }
};

namespace {

// Watertight ray-triangle test (Woop, Benthin, Wald 2013) on the sheared ray. True with t > tMin
// and the barycentric weights of p1 and p2; never NaN.
bool hitTriangle(const RayData& r, const float* p0, const float* p1, const float* p2, float tMin,
                 float& t, float& b1, float& b2) {
    const int kx = r.kx, ky = r.ky, kz = r.kz;
    float akx = p0[kx] - r.origin[kx], aky = p0[ky] - r.origin[ky], akz = p0[kz] - r.origin[kz];
    float bkx = p1[kx] - r.origin[kx], bky = p1[ky] - r.origin[ky], bkz = p1[kz] - r.origin[kz];
    float ckx = p2[kx] - r.origin[kx], cky = p2[ky] - r.origin[ky], ckz = p2[kz] - r.origin[kz];
    float ax = akx - r.sx * akz, ay = aky - r.sy * akz;
    float bx = bkx - r.sx * bkz, by = bky - r.sy * bkz;
    float cx = ckx - r.sx * ckz, cy = cky - r.sy * ckz;
    float u = cx * by - cy * bx;
    float v = ax * cy - ay * cx;
    float w = bx * ay - by * ax;
    // On an edge the single-precision products can round to zero on both sides; redo them in
    // double, which decides the edge consistently for both triangles sharing it.
    if (u == 0.0f || v == 0.0f || w == 0.0f) {
        u = static_cast<float>(double(cx) * double(by) - double(cy) * double(bx));
        v = static_cast<float>(double(ax) * double(cy) - double(ay) * double(cx));
        w = static_cast<float>(double(bx) * double(ay) - double(by) * double(ax));
    }
    if ((u < 0.0f || v < 0.0f || w < 0.0f) && (u > 0.0f || v > 0.0f || w > 0.0f)) return false;
    float det = u + v + w;
    if (det == 0.0f) return false;
    float az = r.sz * akz, bz = r.sz * bkz, cz = r.sz * ckz;
    float tScaled = u * az + v * bz + w * cz;
    float inv = 1.0f / det;
    float hitT = tScaled * inv;
    // A nearly degenerate triangle can give an infinite or NaN distance; neither is a hit.
    if (!(hitT > tMin) || !std::isfinite(hitT)) return false;
    t = hitT;
    b1 = v * inv;
    b2 = w * inv;
    return true;
}

bool hitSphere(const fb::Sphere& s, const RayData& r, float tMin, float& t) {
    // In double: a far-away sphere would lose the discriminant to cancellation in float. The
    // direction need not be unit length (rays carried into an actor's frame are not); for a
    // unit direction a = 1 and every step below is exact as before.
    glm::dvec3 f(double(r.origin[0]) - s.center().x(), double(r.origin[1]) - s.center().y(),
                 double(r.origin[2]) - s.center().z());
    glm::dvec3 d(r.direction[0], r.direction[1], r.direction[2]);
    double a = glm::dot(d, d);
    double b = glm::dot(f, d);
    double radius = s.radius();
    glm::dvec3 perpendicular = f - (b / a) * d;
    double disc = radius * radius - glm::dot(perpendicular, perpendicular);
    if (disc < 0.0) return false;
    double root = std::sqrt(disc * a);
    float t0 = static_cast<float>((-b - root) / a), t1 = static_cast<float>((-b + root) / a);
    if (t0 > tMin) {
        t = t0;
        return true;
    }
    if (t1 > tMin) {
        t = t1;
        return true;
    }
    return false;
}

bool hitPlane(const fb::Plane& p, const RayData& r, float tMin, float& t) {
    // In double, as spheres: a plane's point may lie far from where the ray meets it, and the
    // float products of the two would lose the distance to cancellation.
    glm::dvec3 n(p.normal().x(), p.normal().y(), p.normal().z());
    glm::dvec3 d(r.direction[0], r.direction[1], r.direction[2]);
    glm::dvec3 o(r.origin[0], r.origin[1], r.origin[2]);
    double denom = glm::dot(n, d);
    if (denom == 0.0) return false;
    float hitT = static_cast<float>(
        glm::dot(n, glm::dvec3(p.point().x(), p.point().y(), p.point().z()) - o) / denom);
    if (!(hitT > tMin)) return false;
    t = hitT;
    return true;
}

// What the kernels need of one group for one query.
struct GroupQuery {
    const GroupView& view;
    uint32_t group;
    uint32_t sphereCount;
    uint32_t primitives; // spheres and triangles: references at or past this are skipped
    uint32_t excluded;   // the excluded primitive's reference, or ~0u
    uint64_t keyBase;    // (group + 1) << 32
    std::span<const uint8_t> opaque;

    const float* vertex(uint32_t v) const {
        return reinterpret_cast<const float*>(view.vertices.data()) + size_t{v} * 3;
    }
    bool opaqueSurface(uint32_t surface) const {
        return opaque.empty() || surface >= opaque.size() || opaque[surface] != 0;
    }
};

// Tests one candidate triangle hit against the query; true when an any-hit query is done.
template <bool AnyHit>
inline bool offerTriangle(const GroupQuery& q, uint32_t ref, float t, float b1, float b2,
                          Nearest& best) {
    uint32_t index = ref - q.sphereCount;
    if constexpr (AnyHit) {
        return best.meets(
            t, q.opaqueSurface(fb::triangleSurface(q.view.triangles[index].surface_flags())));
    } else {
        if (best.better(t, q.keyBase | ref))
            best.take(t, q.keyBase | ref, {PrimitiveKind::Triangle, q.group, index}, b1, b2);
        return false;
    }
}

template <bool AnyHit>
inline bool testSphere(const GroupQuery& q, uint32_t ref, const RayData& r, float tMin,
                       Nearest& best) {
    float t;
    if (!hitSphere(q.view.spheres[ref], r, tMin, t)) return false;
    if constexpr (AnyHit) {
        return best.meets(t, q.opaqueSurface(q.view.spheres[ref].surface()));
    } else {
        if (best.better(t, q.keyBase | ref))
            best.take(t, q.keyBase | ref, {PrimitiveKind::Sphere, q.group, ref}, 0.0f, 0.0f);
        return false;
    }
}

template <bool AnyHit>
inline bool testTriangle(const GroupQuery& q, uint32_t ref, const RayData& r, float tMin,
                         Nearest& best) {
    const fb::Triangle& tri = q.view.triangles[ref - q.sphereCount];
    float t, b1, b2;
    if (!hitTriangle(r, q.vertex(tri.v0()), q.vertex(tri.v1()), q.vertex(tri.v2()), tMin, t, b1,
                     b2))
        return false;
    return offerTriangle<AnyHit>(q, ref, t, b1, b2, best);
}

// References first..first+count of `refs` (or the primitives themselves when refs is null).
// Spheres come first, since references are sorted.
struct RefRange {
    const uint32_t* refs;
    uint32_t first, count;
    uint32_t operator[](uint32_t i) const { return refs ? refs[first + i] : first + i; }
};

// The list of a short leaf (octree::kShort): `count` 16-bit values from `values` on.
struct ShortRefRange {
    const uint16_t* values;
    uint32_t count, base;
    uint32_t operator[](uint32_t i) const { return octree::shortRef(values[i], base); }
};

// Calls `visit` with the reference list of leaf cell (first, info): a RefRange, or a
// ShortRefRange for a short leaf.
template <class Visit>
inline bool withLeafRefs(const GroupQuery& q, uint32_t first, uint32_t info, Visit&& visit) {
    if (info & octree::kShort)
        return visit(ShortRefRange{q.view.shortRefs.data() + first, info & octree::kShortMaxCount,
                                   octree::shortBase(info)});
    return visit(RefRange{q.view.refs.data(), first, info});
}

template <bool AnyHit, class Range>
bool leafScalar(const GroupQuery& q, Range range, const RayData& r, float tMin, Nearest& best) {
    for (uint32_t i = 0; i < range.count; ++i) {
        uint32_t ref = range[i];
        if (ref == q.excluded || ref >= q.primitives) continue;
        bool done = ref < q.sphereCount ? testSphere<AnyHit>(q, ref, r, tMin, best)
                                        : testTriangle<AnyHit>(q, ref, r, tMin, best);
        if (AnyHit && done) return true;
    }
    return false;
}

// The walk itself keeps a corrupt octree from reading out of bounds or overflowing its stack,
// so that opening a file need not read every cell and reference (a million-triangle scene
// opens in milliseconds): an inner cell's children must lie in the cell array and sit no
// deeper than kMaxDepth, a leaf's references in the reference array, and each reference must
// name a primitive. A cell that fails is treated as empty. The stack then holds at most seven
// waiting siblings per level, and a ray visits no more cells than a line meets in a grid of
// 2^kMaxDepth cells a side, whatever the cells say.
inline bool childrenInRange(uint32_t level, uint32_t first, uint32_t children, uint32_t cellCount) {
    return level < octree::kMaxDepth && uint64_t{first} + children <= cellCount;
}

// Whether the list of leaf cell (first, info) lies in its array: `refs`, or for a short leaf
// the blocks of eight values of `short_refs` that the SIMD walk reads (octree::shortBlocks).
inline bool leafInRange(const GroupView& gv, uint32_t first, uint32_t info) {
    if (info & octree::kShort)
        return uint64_t{first} + octree::shortBlocks(info & octree::kShortMaxCount) <=
               gv.shortRefs.size();
    return uint64_t{first} + info <= gv.refs.size();
}

// A walk's counts, kept in registers and added to the thread's counters when it ends.
struct Tally {
    TraceCounters& counters;
    uint64_t visits = 0, tests = 0;
    ~Tally() {
        counters.nodeVisits += visits;
        counters.primitiveTests += tests;
    }
};

// The ray's interval in a group's root cube, per axis in front-to-back order: t0 where it crosses
// the near face, t1 the far face, and the widening that keeps the walk conservative. A cell is
// met only within [lower, exit]: from tMin, or where the ray enters the group's content box if
// that is later, to where it leaves the cube or the content box.
struct RootInterval {
    float t0[3], t1[3], widen[3];
    float lower;
    float entry, exit;
};

inline bool rootInterval(const GroupView& gv, const RayData& r, float tMin, float tMax,
                         RootInterval& root) {
    for (int a = 0; a < 3; ++a) {
        bool negative = (r.signMask >> a) & 1u;
        float nearPlane = negative ? gv.boundsHi[a] : gv.boundsLo[a];
        float farPlane = negative ? gv.boundsLo[a] : gv.boundsHi[a];
        root.t0[a] = (nearPlane - r.origin[a]) * r.inv[a];
        root.t1[a] = (farPlane - r.origin[a]) * r.inv[a];
        root.widen[a] = std::max(std::fabs(root.t0[a]), std::fabs(root.t1[a])) * kWalkWiden;
    }
    // The content box's crossings, widened as the cells' are: every primitive lies in the box,
    // so no hit is found outside it.
    float lower = tMin, upper = tMax;
    if (gv.clip)
        for (int a = 0; a < 3; ++a) {
            bool negative = (r.signMask >> a) & 1u;
            float nearPlane = negative ? gv.contentHi[a] : gv.contentLo[a];
            float farPlane = negative ? gv.contentLo[a] : gv.contentHi[a];
            lower = maxps((nearPlane - r.origin[a]) * r.inv[a] - root.widen[a], lower);
            upper = minps((farPlane - r.origin[a]) * r.inv[a] + root.widen[a], upper);
        }
    root.lower = lower;
    root.entry = maxps(root.t0[2] - root.widen[2],
                       maxps(root.t0[1] - root.widen[1], maxps(root.t0[0] - root.widen[0], lower)));
    root.exit = minps(root.t1[2] + root.widen[2],
                      minps(root.t1[1] + root.widen[1], minps(root.t1[0] + root.widen[0], upper)));
    return root.entry <= root.exit;
}

// Where a child the walk meets must start by: the nearest hit so far, or the root's exit if
// that is earlier.
inline float cellLimit(float bestT, const RootInterval& root) {
    return std::min(bestT, root.exit);
}

#ifdef RS_GEOMETRY_SSE2
namespace sse2 {
constexpr bool kAvx2 = false;
#include "render/geometry_simd.inc"
} // namespace sse2
#endif

#ifdef RS_GEOMETRY_AVX2
#pragma GCC push_options
#pragma GCC target("avx2,bmi,bmi2,lzcnt,popcnt")
namespace avx2 {
constexpr bool kAvx2 = true;
#include "render/geometry_simd.inc"
} // namespace avx2
#pragma GCC pop_options
#endif

// The portable walk: the same operations as the SIMD walk (geometry_simd.inc), one lane at a
// time.
template <bool AnyHit>
bool walkScalar(const GroupQuery& q, const RayData& r, float tMin, Nearest& best,
                TraceCounters& counters) {
    const GroupView& gv = q.view;
    RootInterval root;
    if (!rootInterval(gv, r, tMin, best.t, root)) return false;
    Tally tally{counters};
    struct Entry {
        float t0[3], t1[3];
        float entry;
        uint32_t cell;
        uint32_t level;
    };
    Entry stack[kStackSize];
    int top = 0;
    const uint8_t* order = kFrontToBack[r.signMask].data();
    Entry cur{{root.t0[0], root.t0[1], root.t0[2]},
              {root.t1[0], root.t1[1], root.t1[2]},
              root.entry,
              0,
              0};
    const uint32_t cellCount = static_cast<uint32_t>(gv.cells.size());
    // Every cell walked starts no later than the limit: the root and a child met by the ray
    // before it, or one taken from the stack after the same test. Only leaves change it.
    float limit = cellLimit(best.t, root);
    while (true) {
        ++tally.visits;
        const fb::OctreeCell& cell = gv.cells[cur.cell];
        uint32_t first = cell.first(), info = cell.info();
        if (!octree::isInner(info)) {
            if (leafInRange(gv, first, info)) {
                bool done = withLeafRefs(q, first, info, [&](auto range) {
                    tally.tests += range.count;
                    return leafScalar<AnyHit>(q, range, r, tMin, best);
                });
                if (AnyHit && done) return true;
                limit = cellLimit(best.t, root);
            }
        } else if (childrenInRange(cur.level, first, octree::kBitCount[info & 0xFFu], cellCount)) {
            float tm[3], in[2][3], out[2][3];
            for (int a = 0; a < 3; ++a) {
                tm[a] = (cur.t0[a] + cur.t1[a]) * 0.5f;
                in[0][a] = cur.t0[a] - root.widen[a];
                in[1][a] = tm[a] - root.widen[a];
                out[0][a] = tm[a] + root.widen[a];
                out[1][a] = cur.t1[a] + root.widen[a];
            }
            uint32_t mask = info & 0xFFu;
            uint32_t met = 0;
            float enterT[8];
            for (uint32_t k = 0; k < 8; ++k) {
                uint32_t fx = k & 1u, fy = (k >> 1) & 1u, fz = (k >> 2) & 1u;
                float enter = maxps(in[fz][2], maxps(in[fy][1], maxps(in[fx][0], root.lower)));
                float leave = minps(out[fz][2], minps(out[fy][1], minps(out[fx][0], limit)));
                enterT[k] = enter;
                if (enter <= leave) met |= 1u << k;
            }
            met &= order[mask];
            if (met) {
                auto childEntry = [&](int k) {
                    Entry e;
                    for (int a = 0; a < 3; ++a) {
                        bool far = (k >> a) & 1;
                        e.t0[a] = far ? tm[a] : cur.t0[a];
                        e.t1[a] = far ? cur.t1[a] : tm[a];
                    }
                    e.entry = enterT[k];
                    uint32_t child = static_cast<uint32_t>(k) ^ r.signMask;
                    e.cell = first + octree::childSlot(mask, child);
                    e.level = cur.level + 1;
                    return e;
                };
                // First the child holding the entry point, as in the SIMD walk.
                uint32_t k0 = 0;
                for (int a = 0; a < 3; ++a)
                    if (tm[a] < cur.entry) k0 |= 1u << a;
                int nearest = (met >> k0) & 1u ? static_cast<int>(k0) : __builtin_ctz(met);
                float nearestEntry = (met >> k0) & 1u ? cur.entry : enterT[nearest];
                met &= ~(1u << nearest);
                while (met) {
                    int k = highestBit(met);
                    met &= ~(1u << k);
                    stack[top++] = childEntry(k);
                }
                cur = childEntry(nearest);
                cur.entry = nearestEntry;
                continue;
            }
        }
        // The nearest waiting cell that starts no later than the limit; those that start
        // beyond the nearest hit cannot hold a nearer one.
        while (true) {
            if (top == 0) return false;
            const Entry& e = stack[--top];
            if (!(e.entry > limit)) {
                cur = e;
                break;
            }
        }
    }
}

} // namespace

glm::vec3 ActorPose::normalToWorld(const glm::vec3& n) const {
    glm::vec3 w = glm::transpose(inverse) * n;
    float len = glm::length(w);
    return len > 0.0f ? w / len : n;
}

glm::vec3 ActorPose::normalToLocal(const glm::vec3& n) const {
    glm::vec3 l = glm::transpose(linear) * n;
    float len = glm::length(l);
    return len > 0.0f ? l / len : n;
}

SceneGeometry::SceneGeometry(const fb::Scene& scene, GeometryOptions options)
    : planes_(spanOf(scene.planes())), useOctree_(options.octree) {
    if (scene.plane_actors() && scene.plane_actors()->size() == planes_.size()) {
        planeActors_ = {scene.plane_actors()->data(), scene.plane_actors()->size()};
        for (int32_t a : planeActors_) moves_ = moves_ || a >= 0;
    }
#ifdef RS_GEOMETRY_SSE2
    if (options.kernels >= Kernels::Sse2) kernels_ = Kernels::Sse2;
#endif
#ifdef RS_GEOMETRY_AVX2
    if (options.kernels >= Kernels::Avx2 && __builtin_cpu_supports("avx2") &&
        __builtin_cpu_supports("bmi") && __builtin_cpu_supports("bmi2") &&
        __builtin_cpu_supports("lzcnt") && __builtin_cpu_supports("popcnt"))
        kernels_ = Kernels::Avx2;
#endif
    if (scene.groups())
        for (const fb::Group* g : *scene.groups()) {
            GroupView v;
            v.actor = g->actor();
            moves_ = moves_ || v.actor >= 0;
            v.spheres = spanOf(g->spheres());
            v.vertices = spanOf(g->vertices());
            v.normals = spanOf(g->normals());
            v.triangles = spanOf(g->triangles());
            const fb::Octree& o = *g->octree();
            v.octreeBuilt = o.built() && o.cells() && o.cells()->size() > 0;
            v.boundsLo = toGlm(*o.bounds_min());
            v.boundsHi = toGlm(*o.bounds_max());
            v.cells = spanOf(o.cells());
            v.contentLo = v.boundsLo; // where the file has no content box
            v.contentHi = v.boundsHi;
            if (o.content_min() && o.content_max()) {
                v.contentLo = toGlm(*o.content_min());
                v.contentHi = toGlm(*o.content_max());
                v.clip =
                    octree::clipsToContent({v.boundsLo, v.boundsHi}, {v.contentLo, v.contentHi});
            }
            if (o.refs() && o.refs()->size() > 0) v.refs = {o.refs()->data(), o.refs()->size()};
            if (o.short_refs() && o.short_refs()->size() > 0)
                v.shortRefs = {o.short_refs()->data(), o.short_refs()->size()};
            groups_.push_back(v);
        }
    // Octree walks need the rays' inverse directions, triangles their shear.
    fullRays_ = std::any_of(groups_.begin(), groups_.end(), [&](const GroupView& g) {
        return !g.triangles.empty() || (useOctree_ && g.octreeBuilt);
    });
}

fb::Plane SceneGeometry::planeAt(uint32_t index, const ScenePose* pose) const {
    const fb::Plane& p = planes_[index];
    if (planeActors_.empty()) return p;
    const ActorPose* a = pose ? pose->of(planeActors_[index]) : nullptr;
    if (!a) return p;
    glm::vec3 point = a->toWorld(toGlm(p.point())), normal = a->normalToWorld(toGlm(p.normal()));
    return fb::Plane(fb::Vec3(point.x, point.y, point.z), fb::Vec3(normal.x, normal.y, normal.z),
                     p.surface());
}

template <bool AnyHit>
bool SceneGeometry::tracePlane(uint32_t i, const RayData& world, float tMin, Nearest& best,
                               PrimitiveId exclude, std::span<const uint8_t> opaque,
                               TraceCounters& counters, const ScenePose* pose) const {
    ++counters.primitiveTests;
    float t;
    if (exclude == PrimitiveId{PrimitiveKind::Plane, 0, i} ||
        !hitPlane(planeAt(i, pose), world, tMin, t))
        return false;
    if constexpr (AnyHit) {
        uint32_t s = planes_[i].surface();
        return best.meets(t, opaque.empty() || s >= opaque.size() || opaque[s]);
    } else {
        if (best.better(t, i)) best.take(t, i, {PrimitiveKind::Plane, 0, i}, 0.0f, 0.0f);
        return false;
    }
}

template <bool AnyHit>
bool SceneGeometry::traceGroup(uint32_t g, const Ray& ray, const RayData& world, float tMin,
                               Nearest& best, PrimitiveId exclude, std::span<const uint8_t> opaque,
                               TraceCounters& counters, const ScenePose* pose,
                               const uint32_t* only) const {
    const GroupView& gv = groups_[g];
    // A moved group is traced in its own time-0 frame: the ray goes there instead, its
    // direction not renormalised, so distances along it stay those of the world ray.
    const ActorPose* a = pose ? pose->of(gv.actor) : nullptr;
    std::optional<RayData> local;
    if (a) local.emplace(Ray{a->toLocal(ray.origin), a->inverse * ray.direction}, fullRays_);
    const RayData& r = local ? *local : world;
    uint32_t sphereCount = static_cast<uint32_t>(gv.spheres.size());
    uint32_t excluded = ~0u;
    if (exclude.group == g && exclude.kind == PrimitiveKind::Sphere) excluded = exclude.index;
    if (exclude.group == g && exclude.kind == PrimitiveKind::Triangle)
        excluded = sphereCount + exclude.index;
    uint32_t primitives = static_cast<uint32_t>(gv.spheres.size() + gv.triangles.size());
    GroupQuery q{gv, g, sphereCount, primitives, excluded, uint64_t{g + 1} << 32, opaque};
    if (only) { // one primitive of a group without an octree (a shadow subset's)
        ++counters.primitiveTests;
        if (*only == excluded || *only >= primitives) return false;
        return *only < sphereCount ? testSphere<AnyHit>(q, *only, r, tMin, best)
                                   : testTriangle<AnyHit>(q, *only, r, tMin, best);
    }
    // Without an octree (or asked to do without one), every primitive of the group.
    bool walk = useOctree_ && gv.octreeBuilt;
    RefRange all{nullptr, 0, primitives};
    if (!walk) counters.primitiveTests += all.count;
    switch (kernels_) {
#ifdef RS_GEOMETRY_AVX2
    case Kernels::Avx2:
        return walk ? avx2::walk<AnyHit>(q, r, tMin, best, counters)
                    : avx2::leaf<AnyHit>(q, all, r, tMin, best);
#endif
#ifdef RS_GEOMETRY_SSE2
    case Kernels::Sse2:
        return walk ? sse2::walk<AnyHit>(q, r, tMin, best, counters)
                    : sse2::leaf<AnyHit>(q, all, r, tMin, best);
#endif
    default:
        return walk ? walkScalar<AnyHit>(q, r, tMin, best, counters)
                    : leafScalar<AnyHit>(q, all, r, tMin, best);
    }
}

template <bool AnyHit>
bool SceneGeometry::trace(const Ray& ray, float tMin, Nearest& best, PrimitiveId exclude,
                          std::span<const uint8_t> opaque, TraceCounters& counters,
                          const ScenePose* pose, const ShadowSubset* subset) const {
    RayData world(ray, fullRays_);
    // Nearest hits do not depend on the order of the tests (Nearest's keys), any-hit answers
    // neither, so a subset is tested in its own order.
    if (subset && !subset->all) {
        for (uint32_t k = 0; k < subset->planeCount; ++k)
            if (tracePlane<AnyHit>(subset->planes[k], world, tMin, best, exclude, opaque, counters,
                                   pose) &&
                AnyHit)
                return true;
        for (uint32_t k = 0; k < subset->groupCount; ++k) {
            const ShadowSubset::Member& m = subset->groups[k];
            if (traceGroup<AnyHit>(m.group, ray, world, tMin, best, exclude, opaque, counters, pose,
                                   m.whole ? nullptr : &m.ref) &&
                AnyHit)
                return true;
        }
        return AnyHit ? false : best.found;
    }
    for (uint32_t i = 0; i < planes_.size(); ++i)
        if (tracePlane<AnyHit>(i, world, tMin, best, exclude, opaque, counters, pose) && AnyHit)
            return true;
    // Groups are few (the static one and one per moving actor), so the top level is a list:
    // each group's walk starts with its own root box.
    for (uint32_t g = 0; g < groups_.size(); ++g)
        if (traceGroup<AnyHit>(g, ray, world, tMin, best, exclude, opaque, counters, pose,
                               nullptr) &&
            AnyHit)
            return true;
    return AnyHit ? false : best.found;
}

bool SceneGeometry::intersect(const Ray& ray, float tMin, float tMax, PrimitiveId exclude, Hit& hit,
                              TraceCounters& counters, const ScenePose* pose,
                              const ShadowSubset* subset) const {
    Nearest best(tMax);
    if (!trace<false>(ray, tMin, best, exclude, {}, counters, pose, subset)) return false;
    hit = best.hit;
    return true;
}

Occlusion SceneGeometry::occluded(const Ray& ray, float tMin, float tMax, PrimitiveId exclude,
                                  std::span<const uint8_t> opaque, TraceCounters& counters,
                                  const ScenePose* pose, const ShadowSubset* subset) const {
    Nearest segment(tMax);
    if (trace<true>(ray, tMin, segment, exclude, opaque, counters, pose, subset))
        return Occlusion::Blocked;
    return segment.found ? Occlusion::Filtered : Occlusion::Clear;
}

namespace {

// How far a point lies outside the cone with apex `apex`, unit axis `axis` and the disk of
// radius `radius` at distance `length` along it as its base, extended without end beyond the
// disk: positive outside, and never more than the true distance (for a point behind the apex
// it is the distance to the lines the cone's sides lie on, which is less).
double outsideCone(const glm::dvec3& apex, const glm::dvec3& axis, double length, double radius,
                   const glm::dvec3& point) {
    glm::dvec3 v = point - apex;
    double along = glm::dot(v, axis);
    double across = std::sqrt(std::max(0.0, glm::dot(v, v) - along * along));
    return (across * length - along * radius) / std::sqrt(length * length + radius * radius);
}

double maxAbs(const glm::dvec3& v) {
    return std::max({std::fabs(v.x), std::fabs(v.y), std::fabs(v.z)});
}

float maxAbs(const glm::vec3& v) {
    return std::max({std::fabs(v.x), std::fabs(v.y), std::fabs(v.z)});
}

} // namespace

void SceneGeometry::shadowSubset(const glm::vec3& apex, float slack, const glm::vec3& lightCenter,
                                 float lightRadius, PrimitiveId exclude, const ScenePose* pose,
                                 ShadowSubset& out) const {
    out = ShadowSubset{};
    const glm::dvec3 h(apex), l(lightCenter);
    const double length = glm::length(l - h), radius = lightRadius;
    if (!(length > 0.0) || !std::isfinite(length) || !(radius >= 0.0)) {
        out.all = true;
        return;
    }
    const glm::dvec3 axis = (l - h) / length;
    // What the float arithmetic of the rays can add to their spread: the shadow rays' origins,
    // directions and disk points are rounded to float (relative 6e-8 each, a few times over),
    // and the tests below to double (tolerance::kConeMargin).
    const double scale = maxAbs(h) + maxAbs(l) + length + radius;
    auto keep = [&](const glm::dvec3& centre, double r) {
        double margin = slack + tolerance::kConeMargin * (scale + maxAbs(centre) + r);
        return !(outsideCone(h, axis, length, radius, centre) > r + margin);
    };
    for (uint32_t i = 0; i < planes_.size(); ++i) {
        if (exclude == PrimitiveId{PrimitiveKind::Plane, 0, i}) continue;
        const fb::Plane p = planeAt(i, pose);
        glm::dvec3 n(p.normal().x(), p.normal().y(), p.normal().z()), q(toGlm(p.point()));
        double nl = glm::length(n);
        // A segment crosses the plane only between points on its two sides; the apex moves at
        // most `slack` and every disk point lies within `radius` of the light's centre.
        double margin = tolerance::kConeMargin * (scale + maxAbs(q)) * nl;
        double atApex = glm::dot(n, h - q), atLight = glm::dot(n, l - q);
        double reachApex = slack * nl + margin, reachLight = radius * nl + margin;
        bool above = atApex > reachApex && atLight > reachLight;
        bool below = atApex < -reachApex && atLight < -reachLight;
        if (above || below) continue;
        if (!out.addPlane(i)) return;
    }
    for (uint32_t g = 0; g < groups_.size(); ++g) {
        const GroupView& gv = groups_[g];
        // Octrees are kept or dropped whole, by the sphere around their content box (or root
        // cube); a group an actor moves is always kept.
        if (gv.actor >= 0 || (useOctree_ && gv.octreeBuilt)) {
            glm::dvec3 lo(gv.contentLo), hi(gv.contentHi);
            bool moved = gv.actor >= 0;
            if (moved || keep((lo + hi) * 0.5, glm::length(hi - lo) * 0.5))
                if (!out.addGroup(g)) return;
            continue;
        }
        uint32_t sphereCount = static_cast<uint32_t>(gv.spheres.size());
        for (uint32_t k = 0; k < sphereCount; ++k) {
            if (exclude == PrimitiveId{PrimitiveKind::Sphere, g, k}) continue;
            const fb::Sphere& sp = gv.spheres[k];
            if (keep(glm::dvec3(toGlm(sp.center())), std::fabs(double(sp.radius()))))
                if (!out.addPrimitive(g, k)) return;
        }
        for (uint32_t k = 0; k < gv.triangles.size(); ++k) {
            if (exclude == PrimitiveId{PrimitiveKind::Triangle, g, k}) continue;
            const fb::Triangle& t = gv.triangles[k];
            glm::dvec3 a(toGlm(gv.vertices[t.v0()])), b(toGlm(gv.vertices[t.v1()])),
                c(toGlm(gv.vertices[t.v2()]));
            glm::dvec3 centre = (a + b + c) / 3.0;
            double r = std::max(
                {glm::length(a - centre), glm::length(b - centre), glm::length(c - centre)});
            if (keep(centre, r))
                if (!out.addPrimitive(g, sphereCount + k)) return;
        }
    }
}

SurfacePoint SceneGeometry::surfacePoint(const Ray& ray, const Hit& hit,
                                         const ScenePose* pose) const {
    SurfacePoint sp;
    const PrimitiveId& hid = hit.primitive;
    // For a moved group, work in its time-0 frame and carry the results back out; the float
    // transform adds its own rounding to the point's.
    const ActorPose* a = nullptr;
    if (pose && (hid.kind == PrimitiveKind::Sphere || hid.kind == PrimitiveKind::Triangle))
        a = pose->of(groups_[hid.group].actor);
    if (a) {
        Ray local{a->toLocal(ray.origin), a->inverse * ray.direction};
        SurfacePoint l = surfacePoint(local, hit, nullptr);
        glm::vec3 moved = a->linear * l.position;
        float stretch = 0.0f; // the largest row sum of |linear|: how far it can carry an error
        for (int r = 0; r < 3; ++r)
            stretch = std::max(stretch, std::fabs(a->linear[0][r]) + std::fabs(a->linear[1][r]) +
                                            std::fabs(a->linear[2][r]));
        l.position = moved + a->translation;
        l.error = stretch * l.error +
                  tolerance::kPointRounding * (maxAbs(moved) + maxAbs(a->translation));
        l.geometricNormal = a->normalToWorld(l.geometricNormal);
        l.shadingNormal = a->normalToWorld(l.shadingNormal);
        return l;
    }
    // A zero-area triangle that the watertight test still reports (its projected area rounds
    // away from zero) has no normal of its own; it faces the ray instead of giving NaN.
    auto unitOr = [&](glm::vec3 n) {
        float len = glm::length(n);
        return len > 0.0f && std::isfinite(len) ? n / len : -ray.direction;
    };
    // Planes and spheres: the point along the ray, worked out in double and projected onto the
    // surface, then rounded once; so its error is half an ulp of its own coordinates, whatever
    // the magnitude of the ray's origin or of the distance travelled.
    const glm::dvec3 along = glm::dvec3(ray.origin) + double(hit.t) * glm::dvec3(ray.direction);
    const PrimitiveId& id = hit.primitive;
    switch (id.kind) {
    case PrimitiveKind::Plane: {
        const fb::Plane p = planeAt(id.index, pose);
        glm::dvec3 n(toGlm(p.normal())), q(toGlm(p.point()));
        double nn = glm::dot(n, n);
        glm::dvec3 on = nn > 0.0 ? along - n * (glm::dot(n, along - q) / nn) : along;
        sp.position = glm::vec3(on);
        sp.geometricNormal = sp.shadingNormal = toGlm(p.normal());
        sp.surface = p.surface();
        sp.error = tolerance::kPointRounding * maxAbs(sp.position);
        break;
    }
    case PrimitiveKind::Sphere: {
        const fb::Sphere& s = groups_[id.group].spheres[id.index];
        glm::dvec3 c(toGlm(s.center()));
        glm::dvec3 v = along - c;
        double len = glm::length(v);
        if (len > 0.0 && std::isfinite(len)) {
            glm::dvec3 unit = v / len;
            sp.position = glm::vec3(c + std::fabs(double(s.radius())) * unit);
            sp.geometricNormal = sp.shadingNormal = glm::vec3(unit);
        } else {
            sp.position = glm::vec3(along);
            sp.geometricNormal = sp.shadingNormal = -ray.direction;
        }
        sp.surface = s.surface();
        sp.error = tolerance::kPointRounding * maxAbs(sp.position);
        break;
    }
    case PrimitiveKind::Triangle: {
        const GroupView& gv = groups_[id.group];
        const fb::Triangle& t = gv.triangles[id.index];
        glm::vec3 p0 = toGlm(gv.vertices[t.v0()]), p1 = toGlm(gv.vertices[t.v1()]),
                  p2 = toGlm(gv.vertices[t.v2()]);
        // The barycentric point is more accurate than origin + t·direction: three float
        // roundings of terms no larger than the corners. The watertight test meets the same
        // triangle again to within a few ulps of its extent, which the bound covers too.
        float b0 = 1.0f - hit.b1 - hit.b2;
        sp.position = b0 * p0 + hit.b1 * p1 + hit.b2 * p2;
        sp.error = tolerance::kPointRounding *
                   (std::fabs(b0) * maxAbs(p0) + std::fabs(hit.b1) * maxAbs(p1) +
                    std::fabs(hit.b2) * maxAbs(p2) + maxAbs(p1 - p0) + maxAbs(p2 - p0));
        sp.geometricNormal = unitOr(glm::cross(p1 - p0, p2 - p0));
        sp.shadingNormal = sp.geometricNormal;
        if (fb::triangleSmooth(t.surface_flags())) {
            glm::vec3 n = b0 * toGlm(gv.normals[t.v0()]) + hit.b1 * toGlm(gv.normals[t.v1()]) +
                          hit.b2 * toGlm(gv.normals[t.v2()]);
            float len = glm::length(n);
            if (len > 0.0f && std::isfinite(len)) sp.shadingNormal = n / len;
        }
        sp.surface = fb::triangleSurface(t.surface_flags());
        break;
    }
    case PrimitiveKind::None:
        sp.position = glm::vec3(along);
        break;
    }
    return sp;
}

} // namespace rs::render
