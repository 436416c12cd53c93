#include "render/geometry.h"

#include <optional>

#include "octree/octree.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <glm/geometric.hpp>
#include <utility>

#if defined(__SSE2__)
#include <emmintrin.h>
#include <xmmintrin.h>
#define RS_GEOMETRY_SSE2 1
#endif

namespace rs::render {

namespace {

// Child intervals come from their parent's by halving, (t0 + t1) / 2, which rounds once per
// level. Each axis interval is widened by this fraction of the root's largest |t| on that
// axis: more than the (kMaxDepth + 3) ulps the root's slab test and the halvings can cost, so
// a cell the ray touches is never skipped (the idea of Ize 2013, for the parametric walk of
// Revelles et al. 2000).
constexpr float kWiden = 0x1p-18f;
// A direction component of zero has no reciprocal; this stands in for it (with its sign), so
// that every plane crossing is finite and halving never meets ∞ − ∞.
constexpr float kMaxInverse = 1e30f;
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
    return 31 - __builtin_clz(m);
}

} // namespace

// Per-ray constants, computed once per ray: the inverse direction and sign mask for the
// cells, and the shear of the watertight triangle test (the dominant axis becomes z).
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

    explicit RayData(const Ray& ray) {
        for (int a = 0; a < 3; ++a) {
            origin[a] = ray.origin[a];
            // A denormal component would overflow 1/d to ∞ while the ray still crosses planes;
            // flushing it (and −0) to +0 keeps sign and reciprocal consistent. Every test of
            // this ray, brute force too, sees the flushed direction.
            float d = ray.direction[a];
            direction[a] = std::fabs(d) < FLT_MIN ? 0.0f : d;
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
    glm::vec3 n = toGlm(p.normal());
    glm::vec3 d(r.direction[0], r.direction[1], r.direction[2]);
    glm::vec3 o(r.origin[0], r.origin[1], r.origin[2]);
    float denom = glm::dot(n, d);
    if (denom == 0.0f) return false;
    float hitT = glm::dot(n, toGlm(p.point()) - o) / denom;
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
    float tMax; // any-hit queries: the end of the segment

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
        return t < q.tMax && q.opaqueSurface(q.view.triangles[index].surface_flags() & 0x7FFFFFFFu);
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
        return t < q.tMax && q.opaqueSurface(q.view.spheres[ref].surface());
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

template <bool AnyHit>
bool leafScalar(const GroupQuery& q, RefRange range, const RayData& r, float tMin, Nearest& best) {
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
inline bool childrenInRange(uint32_t level, uint32_t first, uint32_t info, uint32_t cellCount) {
    uint32_t count = octree::kBitCount[info & 0xFFu];
    return level < octree::kMaxDepth && first <= cellCount && count <= cellCount - first;
}

// The ray's interval in a group's root cube, per axis in front-to-back order: t0 where it crosses
// the near face, t1 the far face, and the widening that keeps the walk conservative.
struct RootInterval {
    float t0[3], t1[3], widen[3];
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
        root.widen[a] = std::max(std::fabs(root.t0[a]), std::fabs(root.t1[a])) * kWiden;
    }
    root.entry = maxps(root.t0[2] - root.widen[2],
                       maxps(root.t0[1] - root.widen[1], maxps(root.t0[0] - root.widen[0], tMin)));
    root.exit = minps(root.t1[2] + root.widen[2],
                      minps(root.t1[1] + root.widen[1], minps(root.t1[0] + root.widen[0], tMax)));
    return root.entry <= root.exit;
}

#ifdef RS_GEOMETRY_SSE2

inline __m128 blend(__m128 mask, __m128 a, __m128 b) {
    return _mm_or_ps(_mm_and_ps(mask, a), _mm_andnot_ps(mask, b));
}

template <int Axis> inline __m128 pick(__m128 x, __m128 y, __m128 z) {
    return Axis == 0 ? x : Axis == 1 ? y : z;
}

// One vertex as a vector: 16 bytes at once, except for the last vertex of the array, whose
// fourth float would lie past its end.
inline __m128 loadVertex(const GroupQuery& q, uint32_t v) {
    const float* p = q.vertex(v);
    return v + 1 < q.view.vertices.size() ? _mm_loadu_ps(p) : _mm_setr_ps(p[0], p[1], p[2], 0.0f);
}

// The three vertices of four triangles, transposed to one vector per coordinate, each minus
// the ray origin; Kz is the ray's dominant axis, kx and ky follow it.
template <int Kz>
inline void gather4(const GroupQuery& q, const uint32_t* refs, int n, const RayData& r,
                    __m128 out[3][3]) {
    constexpr int Kx = (Kz + 1) % 3, Ky = (Kx + 1) % 3;
    const fb::Triangle* t[4];
    for (int i = 0; i < 4; ++i) t[i] = &q.view.triangles[refs[i < n ? i : 0] - q.sphereCount];
    for (int v = 0; v < 3; ++v) {
        auto index = [&](int i) { return v == 0 ? t[i]->v0() : v == 1 ? t[i]->v1() : t[i]->v2(); };
        __m128 x = loadVertex(q, index(0)), y = loadVertex(q, index(1)),
               z = loadVertex(q, index(2)), w = loadVertex(q, index(3));
        _MM_TRANSPOSE4_PS(x, y, z, w);
        out[v][0] = _mm_sub_ps(pick<Kx>(x, y, z), _mm_set1_ps(r.origin[Kx]));
        out[v][1] = _mm_sub_ps(pick<Ky>(x, y, z), _mm_set1_ps(r.origin[Ky]));
        out[v][2] = _mm_sub_ps(pick<Kz>(x, y, z), _mm_set1_ps(r.origin[Kz]));
    }
}

// Four triangles at once, with exactly the scalar test's operations per lane, so each lane's
// result is bit-identical to hitTriangle's; lanes that need the double-precision edge rule
// go through hitTriangle itself.
template <bool AnyHit>
bool triangles4(const GroupQuery& q, const uint32_t* refs, int n, const RayData& r, float tMin,
                Nearest& best) {
    __m128 p[3][3];
    switch (r.kz) {
    case 0:
        gather4<0>(q, refs, n, r, p);
        break;
    case 1:
        gather4<1>(q, refs, n, r, p);
        break;
    default:
        gather4<2>(q, refs, n, r, p);
        break;
    }
    const __m128 sx = _mm_set1_ps(r.sx), sy = _mm_set1_ps(r.sy), sz = _mm_set1_ps(r.sz);
    __m128 akx = p[0][0], aky = p[0][1], akz = p[0][2];
    __m128 bkx = p[1][0], bky = p[1][1], bkz = p[1][2];
    __m128 ckx = p[2][0], cky = p[2][1], ckz = p[2][2];
    __m128 ax = _mm_sub_ps(akx, _mm_mul_ps(sx, akz)), ay = _mm_sub_ps(aky, _mm_mul_ps(sy, akz));
    __m128 bx = _mm_sub_ps(bkx, _mm_mul_ps(sx, bkz)), by = _mm_sub_ps(bky, _mm_mul_ps(sy, bkz));
    __m128 cx = _mm_sub_ps(ckx, _mm_mul_ps(sx, ckz)), cy = _mm_sub_ps(cky, _mm_mul_ps(sy, ckz));
    __m128 u = _mm_sub_ps(_mm_mul_ps(cx, by), _mm_mul_ps(cy, bx));
    __m128 v = _mm_sub_ps(_mm_mul_ps(ax, cy), _mm_mul_ps(ay, cx));
    __m128 w = _mm_sub_ps(_mm_mul_ps(bx, ay), _mm_mul_ps(by, ax));
    const __m128 zero = _mm_setzero_ps();
    int onEdge = _mm_movemask_ps(
        _mm_or_ps(_mm_cmpeq_ps(u, zero), _mm_or_ps(_mm_cmpeq_ps(v, zero), _mm_cmpeq_ps(w, zero))));
    __m128 anyNegative =
        _mm_or_ps(_mm_cmplt_ps(u, zero), _mm_or_ps(_mm_cmplt_ps(v, zero), _mm_cmplt_ps(w, zero)));
    __m128 anyPositive =
        _mm_or_ps(_mm_cmpgt_ps(u, zero), _mm_or_ps(_mm_cmpgt_ps(v, zero), _mm_cmpgt_ps(w, zero)));
    __m128 det = _mm_add_ps(_mm_add_ps(u, v), w);
    __m128 tScaled = _mm_add_ps(
        _mm_add_ps(_mm_mul_ps(u, _mm_mul_ps(sz, akz)), _mm_mul_ps(v, _mm_mul_ps(sz, bkz))),
        _mm_mul_ps(w, _mm_mul_ps(sz, ckz)));
    __m128 inv = _mm_div_ps(_mm_set1_ps(1.0f), det);
    __m128 t = _mm_mul_ps(tScaled, inv);
    // t > tMin and finite (|t| < ∞ also rejects NaN).
    const __m128 absMask = _mm_castsi128_ps(_mm_set1_epi32(0x7FFFFFFF));
    __m128 ok = _mm_andnot_ps(_mm_and_ps(anyNegative, anyPositive), _mm_cmpneq_ps(det, zero));
    ok = _mm_and_ps(ok, _mm_cmpgt_ps(t, _mm_set1_ps(tMin)));
    ok = _mm_and_ps(ok, _mm_cmplt_ps(_mm_and_ps(t, absMask), _mm_set1_ps(INFINITY)));
    int hits = _mm_movemask_ps(ok) & ~onEdge & ((1 << n) - 1);
    onEdge &= (1 << n) - 1;
    if (!(hits | onEdge)) return false;
    alignas(16) float ts[4], b1s[4], b2s[4];
    _mm_store_ps(ts, t);
    _mm_store_ps(b1s, _mm_mul_ps(v, inv));
    _mm_store_ps(b2s, _mm_mul_ps(w, inv));
    for (int i = 0; i < n; ++i) {
        bool done = false;
        if (hits & (1 << i))
            done = offerTriangle<AnyHit>(q, refs[i], ts[i], b1s[i], b2s[i], best);
        else if (onEdge & (1 << i))
            done = testTriangle<AnyHit>(q, refs[i], r, tMin, best);
        if (AnyHit && done) return true;
    }
    return false;
}

template <bool AnyHit>
bool leafSse(const GroupQuery& q, RefRange range, const RayData& r, float tMin, Nearest& best) {
    uint32_t batch[4];
    int n = 0;
    for (uint32_t i = 0; i < range.count; ++i) {
        uint32_t ref = range[i];
        if (ref == q.excluded || ref >= q.primitives) continue;
        if (ref < q.sphereCount) {
            if (testSphere<AnyHit>(q, ref, r, tMin, best) && AnyHit) return true;
            continue;
        }
        batch[n++] = ref;
        if (n == 4) {
            if (triangles4<AnyHit>(q, batch, 4, r, tMin, best) && AnyHit) return true;
            n = 0;
        }
    }
    if (n == 1) return testTriangle<AnyHit>(q, batch[0], r, tMin, best) && AnyHit;
    if (n > 1) return triangles4<AnyHit>(q, batch, n, r, tMin, best) && AnyHit;
    return false;
}

// The octree walk with SSE2 (Revelles et al. 2000, eight children at once): a cell carries the
// ray's plane crossings t0 (near faces) and t1 (far faces); the split planes are crossed at
// (t0 + t1) / 2, which gives all eight children's intervals in two vectors, with lanes in
// front-to-back order (lane k is child k ^ signMask). The nearest child met is walked next,
// the others wait on the stack far to near.
template <bool AnyHit>
bool walkSse(const GroupQuery& q, const RayData& r, float tMin, Nearest& best,
             TraceCounters& counters) {
    const GroupView& gv = q.view;
    RootInterval root;
    if (!rootInterval(gv, r, tMin, best.t, root)) return false;
    struct alignas(16) Entry {
        __m128 t0, t1;
        float entry;
        uint32_t cell;
        uint32_t level;
    };
    Entry stack[kStackSize];
    int top = 0;
    const __m128 half = _mm_set1_ps(0.5f);
    const __m128 widen = _mm_setr_ps(root.widen[0], root.widen[1], root.widen[2], 0.0f);
    const __m128 tMin4 = _mm_set1_ps(tMin);
    // Lane masks of the far half along each axis, per front-to-back child number k.
    static constexpr uint32_t kAll = 0xFFFFFFFFu;
    alignas(16) static constexpr uint32_t kFar[8][4] = {
        {0, 0, 0, 0},    {kAll, 0, 0, 0},    {0, kAll, 0, 0},    {kAll, kAll, 0, 0},
        {0, 0, kAll, 0}, {kAll, 0, kAll, 0}, {0, kAll, kAll, 0}, {kAll, kAll, kAll, 0}};
    const uint8_t* order = kFrontToBack[r.signMask].data();
    const fb::OctreeCell* cells = gv.cells.data();
    const uint32_t* refs = gv.refs.data();
    const uint32_t cellCount = static_cast<uint32_t>(gv.cells.size());
    const uint32_t refCount = static_cast<uint32_t>(gv.refs.size());

    Entry cur{_mm_setr_ps(root.t0[0], root.t0[1], root.t0[2], 0.0f),
              _mm_setr_ps(root.t1[0], root.t1[1], root.t1[2], 0.0f), root.entry, 0, 0};
    while (true) {
        if (cur.entry <= best.t) {
            ++counters.nodeVisits;
            const fb::OctreeCell& cell = cells[cur.cell];
            uint32_t first = cell.first(), info = cell.info();
            if (!octree::isInner(info)) {
                // Checked here rather than when the file is opened (see inSafeRange).
                if (first <= refCount && info <= refCount - first) {
                    counters.primitiveTests += info;
                    if (leafSse<AnyHit>(q, {refs, first, info}, r, tMin, best) && AnyHit)
                        return true;
                }
            } else if (childrenInRange(cur.level, first, info, cellCount)) {
                // The children are read next; fetch their block while their intervals are worked
                // out.
                _mm_prefetch(reinterpret_cast<const char*>(cells + first), _MM_HINT_T0);
                __m128 t0 = cur.t0, t1 = cur.t1;
                __m128 tm = _mm_mul_ps(_mm_add_ps(t0, t1), half);
                __m128 nearIn = _mm_sub_ps(t0, widen), farIn = _mm_sub_ps(tm, widen);
                __m128 nearOut = _mm_add_ps(tm, widen), farOut = _mm_add_ps(t1, widen);
                __m128 in = _mm_unpacklo_ps(nearIn, farIn), out = _mm_unpacklo_ps(nearOut, farOut);
                __m128 enter = _mm_max_ps(_mm_shuffle_ps(in, in, _MM_SHUFFLE(1, 0, 1, 0)), tMin4);
                enter = _mm_max_ps(_mm_shuffle_ps(in, in, _MM_SHUFFLE(3, 3, 2, 2)), enter);
                __m128 leave = _mm_min_ps(_mm_shuffle_ps(out, out, _MM_SHUFFLE(1, 0, 1, 0)),
                                          _mm_set1_ps(best.t));
                leave = _mm_min_ps(_mm_shuffle_ps(out, out, _MM_SHUFFLE(3, 3, 2, 2)), leave);
                __m128 enterNear =
                    _mm_max_ps(_mm_shuffle_ps(nearIn, nearIn, _MM_SHUFFLE(2, 2, 2, 2)), enter);
                __m128 enterFar =
                    _mm_max_ps(_mm_shuffle_ps(farIn, farIn, _MM_SHUFFLE(2, 2, 2, 2)), enter);
                __m128 leaveNear =
                    _mm_min_ps(_mm_shuffle_ps(nearOut, nearOut, _MM_SHUFFLE(2, 2, 2, 2)), leave);
                __m128 leaveFar =
                    _mm_min_ps(_mm_shuffle_ps(farOut, farOut, _MM_SHUFFLE(2, 2, 2, 2)), leave);
                uint32_t mask = info & 0xFFu;
                uint32_t met =
                    static_cast<uint32_t>(_mm_movemask_ps(_mm_cmple_ps(enterNear, leaveNear)) |
                                          (_mm_movemask_ps(_mm_cmple_ps(enterFar, leaveFar)) << 4));
                met &= order[mask];
                if (met) {
                    alignas(16) float enterT[8];
                    _mm_store_ps(enterT, enterNear);
                    _mm_store_ps(enterT + 4, enterFar);
                    int nearest = __builtin_ctz(met);
                    met &= met - 1;
                    while (met) {
                        int k = highestBit(met);
                        met &= ~(1u << k);
                        __m128 far = _mm_load_ps(reinterpret_cast<const float*>(kFar[k]));
                        uint32_t child = static_cast<uint32_t>(k) ^ r.signMask;
                        stack[top++] = {blend(far, tm, t0), blend(far, t1, tm), enterT[k],
                                        first + octree::childSlot(mask, child), cur.level + 1};
                    }
                    __m128 far = _mm_load_ps(reinterpret_cast<const float*>(kFar[nearest]));
                    uint32_t child = static_cast<uint32_t>(nearest) ^ r.signMask;
                    cur = {blend(far, tm, t0), blend(far, t1, tm), enterT[nearest],
                           first + octree::childSlot(mask, child), cur.level + 1};
                    continue;
                }
            }
        }
        if (top == 0) return false;
        cur = stack[--top];
    }
}

#endif // RS_GEOMETRY_SSE2

// The portable walk: the same operations as walkSse, one lane at a time.
template <bool AnyHit>
bool walkScalar(const GroupQuery& q, const RayData& r, float tMin, Nearest& best,
                TraceCounters& counters) {
    const GroupView& gv = q.view;
    RootInterval root;
    if (!rootInterval(gv, r, tMin, best.t, root)) return false;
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
    const uint32_t refCount = static_cast<uint32_t>(gv.refs.size());
    while (true) {
        if (cur.entry <= best.t) {
            ++counters.nodeVisits;
            const fb::OctreeCell& cell = gv.cells[cur.cell];
            uint32_t first = cell.first(), info = cell.info();
            if (!octree::isInner(info)) {
                if (first <= refCount && info <= refCount - first) {
                    counters.primitiveTests += info;
                    if (leafScalar<AnyHit>(q, {gv.refs.data(), first, info}, r, tMin, best) &&
                        AnyHit)
                        return true;
                }
            } else if (childrenInRange(cur.level, first, info, cellCount)) {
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
                    float enter = maxps(in[fz][2], maxps(in[fy][1], maxps(in[fx][0], tMin)));
                    float leave = minps(out[fz][2], minps(out[fy][1], minps(out[fx][0], best.t)));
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
                    int nearest = __builtin_ctz(met);
                    met &= met - 1;
                    while (met) {
                        int k = highestBit(met);
                        met &= ~(1u << k);
                        stack[top++] = childEntry(k);
                    }
                    cur = childEntry(nearest);
                    continue;
                }
            }
        }
        if (top == 0) return false;
        cur = stack[--top];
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
    simd_ = options.simd;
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
            if (o.refs() && o.refs()->size() > 0) v.refs = {o.refs()->data(), o.refs()->size()};
            groups_.push_back(v);
        }
}

fb::Plane SceneGeometry::planeAt(uint32_t index, const ScenePose* pose) const {
    const fb::Plane& p = planes_[index];
    const ActorPose* a = pose && !planeActors_.empty() ? pose->of(planeActors_[index]) : nullptr;
    if (!a) return p;
    glm::vec3 point = a->toWorld(toGlm(p.point())), normal = a->normalToWorld(toGlm(p.normal()));
    return fb::Plane(fb::Vec3(point.x, point.y, point.z), fb::Vec3(normal.x, normal.y, normal.z), p.surface());
}

template <bool AnyHit>
bool SceneGeometry::trace(const Ray& ray, float tMin, Nearest& best, PrimitiveId exclude,
                          std::span<const uint8_t> opaque, TraceCounters& counters,
                          const ScenePose* pose) const {
    RayData world(ray);
    for (uint32_t i = 0; i < planes_.size(); ++i) {
        ++counters.primitiveTests;
        float t;
        if (exclude == PrimitiveId{PrimitiveKind::Plane, 0, i} || !hitPlane(planeAt(i, pose), world, tMin, t))
            continue;
        if constexpr (AnyHit) {
            uint32_t s = planes_[i].surface();
            if (t < best.t && (opaque.empty() || s >= opaque.size() || opaque[s])) return true;
        } else if (best.better(t, i)) {
            best.take(t, i, {PrimitiveKind::Plane, 0, i}, 0.0f, 0.0f);
        }
    }
    // Groups are few (one today; actors will add one local octree each), so the top level
    // is a list: each group's walk starts with its own root box.
    for (uint32_t g = 0; g < groups_.size(); ++g) {
        const GroupView& gv = groups_[g];
        // A moved group is traced in its own time-0 frame: the ray goes there instead, its
        // direction not renormalised, so distances along it stay those of the world ray.
        const ActorPose* a = pose ? pose->of(gv.actor) : nullptr;
        std::optional<RayData> local;
        if (a) local.emplace(Ray{a->toLocal(ray.origin), a->inverse * ray.direction});
        const RayData& r = local ? *local : world;
        uint32_t sphereCount = static_cast<uint32_t>(gv.spheres.size());
        uint32_t excluded = ~0u;
        if (exclude.group == g && exclude.kind == PrimitiveKind::Sphere) excluded = exclude.index;
        if (exclude.group == g && exclude.kind == PrimitiveKind::Triangle)
            excluded = sphereCount + exclude.index;
        uint32_t primitives = static_cast<uint32_t>(gv.spheres.size() + gv.triangles.size());
        GroupQuery q{gv,     g,     sphereCount, primitives, excluded, uint64_t{g + 1} << 32,
                     opaque, best.t};
        bool done;
        if (!useOctree_ || !gv.octreeBuilt) {
            RefRange all{nullptr, 0, primitives};
            counters.primitiveTests += all.count;
#ifdef RS_GEOMETRY_SSE2
            if (simd_)
                done = leafSse<AnyHit>(q, all, r, tMin, best);
            else
#endif
                done = leafScalar<AnyHit>(q, all, r, tMin, best);
        } else {
#ifdef RS_GEOMETRY_SSE2
            if (simd_)
                done = walkSse<AnyHit>(q, r, tMin, best, counters);
            else
#endif
                done = walkScalar<AnyHit>(q, r, tMin, best, counters);
        }
        if (AnyHit && done) return true;
    }
    return AnyHit ? false : best.found;
}

bool SceneGeometry::intersect(const Ray& ray, float tMin, float tMax, PrimitiveId exclude, Hit& hit,
                              TraceCounters& counters, const ScenePose* pose) const {
    Nearest best(tMax);
    if (!trace<false>(ray, tMin, best, exclude, {}, counters, pose)) return false;
    hit = best.hit;
    return true;
}

bool SceneGeometry::occluded(const Ray& ray, float tMin, float tMax, PrimitiveId exclude,
                             std::span<const uint8_t> opaque, TraceCounters& counters,
                             const ScenePose* pose) const {
    Nearest segment(tMax);
    return trace<true>(ray, tMin, segment, exclude, opaque, counters, pose);
}

SurfacePoint SceneGeometry::surfacePoint(const Ray& ray, const Hit& hit, const ScenePose* pose) const {
    SurfacePoint sp;
    sp.position = ray.origin + hit.t * ray.direction;
    const PrimitiveId& hid = hit.primitive;
    // For a moved group, work in its time-0 frame and carry the results back out.
    const ActorPose* a = nullptr;
    if (pose && (hid.kind == PrimitiveKind::Sphere || hid.kind == PrimitiveKind::Triangle))
        a = pose->of(groups_[hid.group].actor);
    if (a) {
        Ray local{a->toLocal(ray.origin), a->inverse * ray.direction};
        SurfacePoint l = surfacePoint(local, hit, nullptr);
        l.position = a->toWorld(l.position);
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
    const PrimitiveId& id = hit.primitive;
    switch (id.kind) {
    case PrimitiveKind::Plane: {
        const fb::Plane p = planeAt(id.index, pose);
        sp.geometricNormal = sp.shadingNormal = toGlm(p.normal());
        sp.surface = p.surface();
        break;
    }
    case PrimitiveKind::Sphere: {
        const fb::Sphere& s = groups_[id.group].spheres[id.index];
        sp.geometricNormal = sp.shadingNormal = unitOr(sp.position - toGlm(s.center()));
        sp.surface = s.surface();
        break;
    }
    case PrimitiveKind::Triangle: {
        const GroupView& gv = groups_[id.group];
        const fb::Triangle& t = gv.triangles[id.index];
        glm::vec3 p0 = toGlm(gv.vertices[t.v0()]), p1 = toGlm(gv.vertices[t.v1()]),
                  p2 = toGlm(gv.vertices[t.v2()]);
        // The barycentric point is more accurate than origin + t·direction.
        float b0 = 1.0f - hit.b1 - hit.b2;
        sp.position = b0 * p0 + hit.b1 * p1 + hit.b2 * p2;
        sp.geometricNormal = unitOr(glm::cross(p1 - p0, p2 - p0));
        sp.shadingNormal = sp.geometricNormal;
        if (t.surface_flags() & 0x80000000u) {
            glm::vec3 n = b0 * toGlm(gv.normals[t.v0()]) + hit.b1 * toGlm(gv.normals[t.v1()]) +
                          hit.b2 * toGlm(gv.normals[t.v2()]);
            float len = glm::length(n);
            if (len > 0.0f && std::isfinite(len)) sp.shadingNormal = n / len;
        }
        sp.surface = t.surface_flags() & 0x7FFFFFFFu;
        break;
    }
    case PrimitiveKind::None:
        break;
    }
    return sp;
}

} // namespace rs::render
