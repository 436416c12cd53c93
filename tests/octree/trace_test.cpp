// The octree walk against brute force: the same nearest hit (primitive and distance, bit for
// bit) for millions of random rays, rays along cell planes and through cell corners; the SSE2
// and portable kernels agree; watertightness of a closed mesh; degenerate triangles.
#include "octree/octree.h"
#include "octree_scenes.h"
#include "render/geometry.h"

#include <atomic>
#include <cmath>
#include <cstring>
#include <glm/glm.hpp>
#include <gtest/gtest.h>
#include <iostream>
#include <random>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

namespace rs {
namespace {

using render::GeometryOptions;
using render::Hit;
using render::Kernels;
using render::Occlusion;
using render::PrimitiveId;
using render::Ray;
using render::SceneGeometry;
using render::TraceCounters;

constexpr float kInf = INFINITY;

#if defined(__SANITIZE_ADDRESS__)
constexpr int kScale = 20; // sanitizer builds run these loops twenty times shorter
#else
constexpr int kScale = 1;
#endif

struct Probe {
    bool found = false;
    Hit hit;
};

Probe probe(const SceneGeometry& g, const Ray& r, float tMin = 0.0f, float tMax = kInf,
            PrimitiveId exclude = {}) {
    Probe p;
    TraceCounters c;
    p.found = g.intersect(r, tMin, tMax, exclude, p.hit, c);
    return p;
}

uint32_t bits(float f) {
    uint32_t b;
    std::memcpy(&b, &f, 4);
    return b;
}

bool same(const Probe& a, const Probe& b) {
    if (a.found != b.found) return false;
    if (!a.found) return true;
    return a.hit.primitive == b.hit.primitive && bits(a.hit.t) == bits(b.hit.t) &&
           bits(a.hit.b1) == bits(b.hit.b1) && bits(a.hit.b2) == bits(b.hit.b2);
}

std::string describe(const Ray& r, const Probe& a, const Probe& b) {
    char buf[400];
    std::snprintf(buf, sizeof buf,
                  "ray o=(%.9g,%.9g,%.9g) d=(%.9g,%.9g,%.9g): octree %d kind %d #%u t=%.9g, "
                  "brute force %d kind %d #%u t=%.9g",
                  r.origin.x, r.origin.y, r.origin.z, r.direction.x, r.direction.y, r.direction.z,
                  a.found, int(a.hit.primitive.kind), a.hit.primitive.index, a.hit.t, b.found,
                  int(b.hit.primitive.kind), b.hit.primitive.index, b.hit.t);
    return buf;
}

// Runs `rays` rays made by `make(i, rng)` through every pair of geometries and counts
// disagreements; reports the first few.
template <class Make>
void expectSameHits(const std::vector<const SceneGeometry*>& geometries, size_t rays, Make make,
                    uint64_t* hits = nullptr) {
    std::atomic<size_t> mismatches{0}, found{0};
    tbb::parallel_for(tbb::blocked_range<size_t>(0, rays, 4096), [&](const auto& range) {
        std::mt19937 rng(static_cast<uint32_t>(range.begin() * 7919u + 17u));
        for (size_t i = range.begin(); i != range.end(); ++i) {
            Ray r = make(i, rng);
            Probe reference = probe(*geometries[0], r);
            if (reference.found) ++found;
            for (size_t k = 1; k < geometries.size(); ++k) {
                Probe other = probe(*geometries[k], r);
                if (!same(other, reference) && mismatches++ < 5)
                    ADD_FAILURE() << "geometry " << k << ": " << describe(r, other, reference);
            }
        }
    });
    EXPECT_EQ(mismatches.load(), 0u);
    if (hits) *hits = found.load();
}

// The fastest kernels this machine has (AVX2 on most), SSE2 and the portable ones.
struct Geometries {
    SceneGeometry octreeFast, octreeSse2, octreeScalar, bruteFast, bruteScalar;
    explicit Geometries(const fb::Scene& s)
        : octreeFast(s, {true, Kernels::Avx2}), octreeSse2(s, {true, Kernels::Sse2}),
          octreeScalar(s, {true, Kernels::Portable}), bruteFast(s, {false, Kernels::Avx2}),
          bruteScalar(s, {false, Kernels::Portable}) {}
};

TEST(OctreeTrace, RandomRaysFindTheSameNearestHitAsBruteForce) {
    std::mt19937 rng(1);
    auto file = test::compileGroup(test::randomSoup(rng, 400, 40));
    ASSERT_TRUE(test::sceneOf(file).groups()->Get(0)->octree()->built());
    ASSERT_GT(test::sceneOf(file).groups()->Get(0)->octree()->short_refs()->size(), 0u)
        << "a soup of big triangles is over the budget: 16-bit lists";
    Geometries g(test::sceneOf(file));
    // Rays from inside and outside the soup, towards random points of it.
    const size_t rays = 1'000'000 / kScale;
    uint64_t hits = 0;
    expectSameHits(
        {&g.bruteFast, &g.octreeFast}, rays,
        [](size_t i, std::mt19937& random) {
            glm::vec3 o = test::randomInBox(random, glm::vec3(i % 3 ? -1.3f : -6.0f),
                                            glm::vec3(i % 3 ? 1.3f : 6.0f));
            glm::vec3 target = test::randomInBox(random, glm::vec3(-1), glm::vec3(1));
            glm::vec3 d = target - o;
            float l = glm::length(d);
            return Ray{o, l > 0 ? d / l : glm::vec3(0, 0, 1)};
        },
        &hits);
    EXPECT_GT(hits, rays / 2) << "most rays should hit something";
}

TEST(OctreeTrace, EveryKernelGivesTheSameHits) {
    std::mt19937 rng(2);
    auto file = test::compileGroup(test::randomSoup(rng, 300, 30));
    Geometries g(test::sceneOf(file));
#if defined(__SSE2__)
    EXPECT_EQ(g.octreeSse2.kernels(), Kernels::Sse2);
    EXPECT_GE(g.octreeFast.kernels(), Kernels::Sse2);
    if (g.octreeFast.kernels() != Kernels::Avx2)
        std::cout << "[   NOTE   ] this processor has no AVX2: its kernels are not compared\n";
#endif
    EXPECT_EQ(g.octreeScalar.kernels(), Kernels::Portable);
    expectSameHits({&g.octreeFast, &g.octreeSse2, &g.octreeScalar, &g.bruteScalar},
                   200'000 / kScale, [](size_t, std::mt19937& random) {
                       glm::vec3 o = test::randomInBox(random, glm::vec3(-2), glm::vec3(2));
                       return Ray{o, test::randomDirection(random)};
                   });
}

TEST(OctreeTrace, SegmentsAndExclusionMatchBruteForce) {
    std::mt19937 rng(3);
    auto file = test::compileGroup(test::randomSoup(rng, 300, 30));
    Geometries g(test::sceneOf(file));
    size_t mismatches = 0;
    for (int i = 0; i < 100'000 / kScale; ++i) {
        Ray r{test::randomInBox(rng, glm::vec3(-1.5f), glm::vec3(1.5f)),
              test::randomDirection(rng)};
        Probe first = probe(g.bruteFast, r);
        if (!first.found) continue;
        // The next hit beyond the first, without the first primitive, and a segment ending
        // exactly at the first hit (which must not find it).
        float tMin = first.hit.t * 0.5f, tMax = first.hit.t;
        Probe a = probe(g.octreeFast, r, 0.0f, kInf, first.hit.primitive);
        Probe b = probe(g.bruteFast, r, 0.0f, kInf, first.hit.primitive);
        Probe c = probe(g.octreeFast, r, tMin, tMax);
        Probe d = probe(g.bruteFast, r, tMin, tMax);
        Probe e = probe(g.octreeScalar, r, tMin, tMax);
        Probe f = probe(g.octreeSse2, r, tMin, tMax);
        if (!same(a, b) || !same(c, d) || !same(c, e) || !same(c, f)) ++mismatches;
        EXPECT_FALSE(c.found && c.hit.primitive == first.hit.primitive);
    }
    EXPECT_EQ(mismatches, 0u);
}

TEST(OctreeTrace, OccludedAgreesWithTheNearestHits) {
    std::mt19937 rng(4);
    const uint32_t surfaces = 4;
    auto file = test::compileGroup(test::randomSoup(rng, 300, 40, surfaces), 3, surfaces);
    const fb::Scene& scene = test::sceneOf(file);
    Geometries g(scene);
    const std::vector<uint8_t> opaque = {1, 0, 1, 0}; // surfaces 1 and 3 let light through
    auto surfaceOf = [&](const SceneGeometry& geo, const Ray& r, const Hit& h) {
        return geo.surfacePoint(r, h).surface;
    };
    size_t mismatches = 0, blocked = 0, filtered = 0;
    for (int i = 0; i < 50'000 / kScale; ++i) {
        glm::vec3 from = test::randomInBox(rng, glm::vec3(-1.2f), glm::vec3(1.2f));
        glm::vec3 to = test::randomInBox(rng, glm::vec3(-1.2f), glm::vec3(1.2f));
        float dist = glm::length(to - from);
        if (dist < 1e-3f) continue;
        Ray r{from, (to - from) / dist};
        TraceCounters c;
        // Every hit on the segment in order; blocked when one of them is opaque.
        bool expectAny = probe(g.bruteFast, r, 0.0f, dist).found;
        bool expectOpaque = false;
        float tMin = 0.0f;
        while (true) {
            Probe p = probe(g.bruteFast, r, tMin, dist);
            if (!p.found) break;
            if (opaque[surfaceOf(g.bruteFast, r, p.hit)]) {
                expectOpaque = true;
                break;
            }
            tMin = p.hit.t;
        }
        blocked += expectOpaque;
        // With every surface opaque any hit blocks; otherwise a segment that meets only
        // surfaces letting light through is filtered, not clear.
        Occlusion any = expectAny ? Occlusion::Blocked : Occlusion::Clear;
        Occlusion some = expectOpaque ? Occlusion::Blocked
                         : expectAny  ? Occlusion::Filtered
                                      : Occlusion::Clear;
        filtered += some == Occlusion::Filtered;
        for (const SceneGeometry* geo :
             {&g.octreeFast, &g.octreeSse2, &g.octreeScalar, &g.bruteScalar}) {
            if (geo->occluded(r, 0.0f, dist, {}, {}, c) != any) ++mismatches;
            if (geo->occluded(r, 0.0f, dist, {}, opaque, c) != some) ++mismatches;
        }
    }
    EXPECT_EQ(mismatches, 0u);
    EXPECT_GT(blocked, 1000u / kScale);
    EXPECT_GT(filtered, 100u / kScale);
}

// Every ray from inside a closed mesh hits it, including rays aimed exactly at its vertices and
// at points of its edges, where a test that is not watertight lets rays slip between triangles.
TEST(OctreeTrace, ClosedMeshHasNoHolesAtVerticesAndEdges) {
    scene::Group sphere = test::tessellatedSphere(48, 96, glm::vec3(0.25f, -0.5f, 0.125f), 2.0f);
    auto file = test::compileGroup(sphere);
    ASSERT_EQ(test::sceneOf(file).groups()->Get(0)->octree()->short_refs()->size(), 0u)
        << "a closed mesh is within the budget: 32-bit lists";
    Geometries g(test::sceneOf(file));
    const size_t rays = 1'000'000 / kScale;
    std::atomic<size_t> escapes{0}, scalarEscapes{0}, mismatches{0};
    tbb::parallel_for(tbb::blocked_range<size_t>(0, rays, 4096), [&](const auto& range) {
        std::mt19937 rng(static_cast<uint32_t>(range.begin() + 99));
        std::uniform_int_distribution<size_t> vertex(0, sphere.vertices.size() - 1);
        std::uniform_int_distribution<size_t> triangle(0, sphere.triangles.size() - 1);
        std::uniform_real_distribution<float> u(0.0f, 1.0f);
        for (size_t i = range.begin(); i != range.end(); ++i) {
            glm::vec3 o = i % 4 == 0
                              ? glm::vec3(0.25f, -0.5f, 0.125f)
                              : glm::vec3(0.25f, -0.5f, 0.125f) +
                                    test::randomInBox(rng, glm::vec3(-1.2f), glm::vec3(1.2f));
            glm::vec3 target;
            if (i % 2 == 0) {
                target = sphere.vertices[vertex(rng)];
            } else {
                const auto& t = sphere.triangles[triangle(rng)];
                int e = static_cast<int>(i / 2 % 3);
                glm::vec3 a = sphere.vertices[t.v[e]], b = sphere.vertices[t.v[(e + 1) % 3]];
                float s = i % 7 == 1 ? 0.5f : u(rng);
                target = a + s * (b - a);
            }
            Ray r{o, glm::normalize(target - o)};
            Probe p = probe(g.octreeFast, r);
            if (!p.found) ++escapes;
            if (i % 10 == 0) {
                Probe q = probe(g.octreeScalar, r);
                if (!q.found) ++scalarEscapes;
                if (!same(q, p)) ++mismatches;
            }
            if (i % 50 == 0 && !same(probe(g.bruteFast, r), p)) ++mismatches;
        }
    });
    EXPECT_EQ(escapes.load(), 0u);
    EXPECT_EQ(scalarEscapes.load(), 0u);
    EXPECT_EQ(mismatches.load(), 0u);
}

// The split planes of the octree the builder will make for `g` (its root is a cube around the
// primitives), down to `levels` levels: sorted coordinates per axis.
std::array<std::vector<float>, 3> cellPlanes(const octree::Box& root, int levels) {
    std::array<std::vector<float>, 3> planes;
    for (int a = 0; a < 3; ++a) {
        std::vector<float> p = {root.lo[a], root.hi[a]};
        for (int l = 0; l < levels; ++l) {
            std::vector<float> next;
            for (size_t i = 0; i + 1 < p.size(); ++i)
                next.insert(next.end(), {p[i], octree::midpoint(p[i], p[i + 1])});
            next.push_back(p.back());
            p = next;
        }
        planes[a] = p;
    }
    return planes;
}

// Rays lying exactly in cell planes, running along cell edges, starting at and passing through
// cell corners, into a scene whose triangles have their vertices on those planes.
TEST(OctreeTrace, RaysAlongCellPlanesAndThroughCornersMatchBruteForce) {
    std::mt19937 rng(5);
    scene::Group g = test::randomSoup(rng, 150, 10);
    // Learn the root cube from the builder, then add triangles on its planes; they lie inside
    // the root, so the root does not change.
    std::vector<octree::Sphere> spheres;
    for (auto& s : g.spheres) spheres.push_back({s.center, s.radius});
    std::vector<std::array<uint32_t, 3>> tris;
    for (auto& t : g.triangles) tris.push_back(t.v);
    octree::Box root = octree::build({spheres, g.vertices, tris}, {}).bounds;
    auto planes = cellPlanes(root, 3);
    std::uniform_int_distribution<size_t> pick(1, planes[0].size() - 2);
    auto onPlanes = [&]() {
        return glm::vec3(planes[0][pick(rng)], planes[1][pick(rng)], planes[2][pick(rng)]);
    };
    for (int i = 0; i < 200; ++i) {
        uint32_t base = uint32_t(g.vertices.size());
        glm::vec3 a = onPlanes(), b = onPlanes(), c = onPlanes();
        if (i % 3 == 0) b.x = a.x, c.x = a.x; // lying in a plane x = const
        g.vertices.insert(g.vertices.end(), {a, b, c});
        g.triangles.push_back({{base, base + 1, base + 2}, 0, false});
    }
    auto file = test::compileGroup(g);
    const fb::Octree& o = *test::sceneOf(file).groups()->Get(0)->octree();
    ASSERT_EQ(o.bounds_min()->x(), root.lo.x);
    ASSERT_EQ(o.bounds_max()->z(), root.hi.z);
    ASSERT_GE(o.depth(), 3u);
    Geometries geo(test::sceneOf(file));
    expectSameHits({&geo.bruteFast, &geo.octreeFast, &geo.octreeSse2, &geo.octreeScalar},
                   400'000 / kScale, [&](size_t i, std::mt19937& r) {
                       std::uniform_int_distribution<size_t> p(0, planes[0].size() - 1);
                       glm::vec3 corner(planes[0][p(r)], planes[1][p(r)], planes[2][p(r)]);
                       glm::vec3 d = test::randomDirection(r);
                       switch (i % 4) {
                       case 0: { // in a plane: one direction component exactly zero
                           int axis = static_cast<int>(i / 4 % 3);
                           d[axis] = 0.0f;
                           d = glm::normalize(d);
                           glm::vec3 from = test::randomInBox(r, root.lo, root.hi);
                           from[axis] = corner[axis];
                           return Ray{from, d};
                       }
                       case 1: { // along a cell edge: two components zero
                           glm::vec3 axis(0.0f);
                           axis[static_cast<int>(i / 4 % 3)] = (i / 12) % 2 ? 1.0f : -1.0f;
                           return Ray{corner, axis};
                       }
                       case 2: // from a corner
                           return Ray{corner, d};
                       default: { // through a corner from outside
                           glm::vec3 from = corner - 3.0f * d;
                           return Ray{from, glm::normalize(corner - from)};
                       }
                       }
                   });
}

// Triangles lying in cell planes, folded along them and fanned around cell corners (as in a
// Sierpinski tetrahedron): the builder keeps a triangle that only touches a split plane on its
// own side, so rays aimed at these triangles, their edges and their corners must still find
// what brute force finds. Run near the origin and with the scene's centre almost one root side
// away from it, where the builder still applies that rule and rounding is largest against the
// walk's widening.
TEST(OctreeTrace, RaysAtTrianglesOnCellPlanesMatchBruteForce) {
    for (float offset : {0.0f, 0.95f}) {
        SCOPED_TRACE("scene centre offset " + std::to_string(offset) + " root sides");
        std::mt19937 rng(6);
        scene::Group g = test::randomSoup(rng, 150, 0);
        glm::vec3 shift(offset * 2.6f); // the soup spans about 2.6
        for (glm::vec3& v : g.vertices) v += shift;
        std::vector<std::array<uint32_t, 3>> tris;
        for (auto& t : g.triangles) tris.push_back(t.v);
        octree::Box root = octree::build({{}, g.vertices, tris}, {}).bounds;
        auto planes = cellPlanes(root, 3);
        std::uniform_int_distribution<size_t> pick(2, planes[0].size() - 3);
        uint32_t special = uint32_t(g.triangles.size());
        auto add = [&](glm::vec3 a, glm::vec3 b, glm::vec3 c) {
            uint32_t base = uint32_t(g.vertices.size());
            g.vertices.insert(g.vertices.end(), {a, b, c});
            g.triangles.push_back({{base, base + 1, base + 2}, 0, false});
        };
        for (int i = 0; i < 120; ++i) {
            glm::vec3 corner(planes[0][pick(rng)], planes[1][pick(rng)], planes[2][pick(rng)]);
            glm::vec3 step = (root.hi - root.lo) / 16.0f;
            int axis = i % 3, u = (axis + 1) % 3, w = (axis + 2) % 3;
            glm::vec3 du(0.0f), dw(0.0f), dn(0.0f);
            du[u] = step[u];
            dw[w] = step[w];
            dn[axis] = step[axis];
            switch (i / 3 % 4) {
            case 0: // in the plane through the corner
                add(corner, corner + du, corner + dw);
                break;
            case 1: // folded along a cell edge: one half each side of the plane
                add(corner, corner + du, corner + dw + dn);
                add(corner, corner + du, corner + dw - dn);
                break;
            case 2: // a fan of four around the corner, each touching the planes through it
                add(corner, corner + du + dn, corner + dw + dn);
                add(corner, corner - du + dn, corner - dw + dn);
                add(corner, corner + du - dn, corner - dw - dn);
                add(corner, corner - du - dn, corner + dw - dn);
                break;
            default: // standing on the plane with an edge in it
                add(corner, corner + du, corner + 0.5f * du + dn);
            }
        }
        auto file = test::compileGroup(g);
        const fb::Octree& o = *test::sceneOf(file).groups()->Get(0)->octree();
        ASSERT_EQ(o.bounds_min()->x(), root.lo.x);
        ASSERT_GE(o.depth(), 3u);
        Geometries geo(test::sceneOf(file));
        uint32_t count = uint32_t(g.triangles.size()) - special;
        uint64_t hits = 0;
        expectSameHits(
            {&geo.bruteScalar, &geo.octreeFast, &geo.octreeSse2, &geo.octreeScalar},
            300'000 / kScale,
            [&](size_t i, std::mt19937& r) {
                const auto& t = g.triangles[special + r() % count].v;
                glm::vec3 a = g.vertices[t[0]], b = g.vertices[t[1]], c = g.vertices[t[2]];
                std::uniform_real_distribution<float> unit(0.0f, 1.0f);
                float x = unit(r), y = unit(r);
                if (x + y > 1.0f) x = 1.0f - x, y = 1.0f - y;
                glm::vec3 target = i % 3 == 0   ? a + x * (b - a) + y * (c - a) // inside
                                   : i % 3 == 1 ? a + x * (b - a)               // on an edge
                                                : (i % 2 ? a : c);              // a corner
                // From close by (the walk's widening is smallest), from outside the root and
                // from far away (the origin's rounding is largest).
                float reach = i % 4 == 3 ? 40.0f : i % 2 ? 0.05f : 1.5f;
                glm::vec3 from = target + reach * (root.hi - root.lo) * test::randomDirection(r);
                glm::vec3 d = target - from;
                float l = glm::length(d);
                return Ray{from, l > 0 ? d / l : glm::vec3(0, 0, 1)};
            },
            &hits);
        EXPECT_GT(hits, 250'000u / kScale) << "the rays aim at triangles";
    }
}

// Repeated and collinear points, slivers and nearly zero-area triangles: no NaN distances or
// weights, finite normals, and the same hits as brute force.
TEST(OctreeTrace, DegenerateTrianglesGiveNoNaNsAndNoHoles) {
    std::mt19937 rng(6);
    scene::Group g = test::randomSoup(rng, 100, 0);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    for (int i = 0; i < 300; ++i) {
        glm::vec3 a = test::randomInBox(rng, glm::vec3(-1), glm::vec3(1));
        glm::vec3 b = test::randomInBox(rng, glm::vec3(-1), glm::vec3(1));
        glm::vec3 c;
        switch (i % 5) {
        case 0:
            c = a;
            break; // repeated point
        case 1:
            c = a + 0.5f * (b - a);
            break; // collinear
        case 2:
            c = a + 1e-7f * glm::vec3(u(rng), u(rng), u(rng));
            break; // sliver
        case 3:
            b = a + 1e-30f * glm::vec3(1, 2, 3), c = a + 1e-30f * glm::vec3(3, 1, 2);
            break;
        default:
            b = a, c = a;
            break; // a point
        }
        uint32_t base = uint32_t(g.vertices.size());
        g.vertices.insert(g.vertices.end(), {a, b, c});
        g.triangles.push_back({{base, base + 1, base + 2}, 0, false});
    }
    auto file = test::compileGroup(g);
    Geometries geo(test::sceneOf(file));
    size_t bad = 0;
    for (int i = 0; i < 200'000 / kScale; ++i) {
        // Aim at the degenerate triangles' points.
        const auto& t = g.triangles[100 + i % 300];
        glm::vec3 target = g.vertices[t.v[i % 3]];
        glm::vec3 o = test::randomInBox(rng, glm::vec3(-2), glm::vec3(2));
        Ray r{o, glm::normalize(target - o)};
        for (const SceneGeometry* s : {&geo.octreeFast, &geo.octreeSse2, &geo.octreeScalar}) {
            Probe p = probe(*s, r);
            if (!p.found) continue;
            bool finite =
                std::isfinite(p.hit.t) && std::isfinite(p.hit.b1) && std::isfinite(p.hit.b2);
            render::SurfacePoint sp = s->surfacePoint(r, p.hit);
            finite = finite && std::isfinite(sp.geometricNormal.x) &&
                     std::isfinite(sp.shadingNormal.y) && std::isfinite(sp.position.z) &&
                     std::abs(glm::length(sp.geometricNormal) - 1) < 1e-3f;
            if (!finite || !same(p, probe(geo.bruteFast, r))) ++bad;
        }
    }
    EXPECT_EQ(bad, 0u);
}

// A group with leaves of both kinds: small triangles numbered 70 000 apart share cells with
// each other (32-bit lists) and with spheres (16-bit lists where they fit), and the far
// cluster between them keeps the group over the budget.
TEST(OctreeTrace, SixteenAndThirtyTwoBitListsInOneGroupMatchBruteForce) {
    std::mt19937 rng(11);
    scene::Group g;
    for (int i = 0; i < 50; ++i)
        g.spheres.push_back({test::randomInBox(rng, glm::vec3(-0.5f), glm::vec3(0.5f)), 0.03f, 0});
    auto cluster = [&](glm::vec3 centre, float size, int count) {
        for (int i = 0; i < count; ++i) {
            uint32_t b = uint32_t(g.vertices.size());
            glm::vec3 p = centre + test::randomInBox(rng, glm::vec3(-size), glm::vec3(size));
            g.vertices.insert(g.vertices.end(), {p, p + 0.05f * test::randomDirection(rng),
                                                 p + 0.05f * test::randomDirection(rng)});
            g.triangles.push_back({{b, b + 1, b + 2}, 0, false});
        }
    };
    cluster(glm::vec3(0.0f), 0.5f, 500);
    cluster(glm::vec3(20.0f), 2.0f, 70000);
    cluster(glm::vec3(0.0f), 0.5f, 500);
    auto file = test::compileGroup(g);
    const fb::Octree& o = *test::sceneOf(file).groups()->Get(0)->octree();
    size_t shortLeaves = 0, longLeaves = 0;
    for (const fb::OctreeCell* c : *o.cells())
        if (!octree::isInner(c->info()))
            (octree::isShortLeaf(c->info()) ? shortLeaves : longLeaves)++;
    ASSERT_GT(shortLeaves, 100u);
    ASSERT_GT(longLeaves, 100u);
    Geometries geo(test::sceneOf(file));
    uint64_t hits = 0;
    expectSameHits(
        {&geo.bruteFast, &geo.octreeFast, &geo.octreeSse2, &geo.octreeScalar}, 10'000 / kScale,
        [](size_t i, std::mt19937& r) {
            glm::vec3 from = test::randomInBox(r, glm::vec3(i % 2 ? -0.6f : -3.0f),
                                               glm::vec3(i % 2 ? 0.6f : 3.0f));
            glm::vec3 d = test::randomInBox(r, glm::vec3(-0.5f), glm::vec3(0.5f)) - from;
            float l = glm::length(d);
            return Ray{from, l > 0 ? d / l : glm::vec3(0, 0, 1)};
        },
        &hits);
    EXPECT_GT(hits, 10'000u / kScale / 4) << "of the rays hit something";
}

// A flat group: its content box has about half the root cube's area, so the walk clips rays
// to it. Rays that enter the cube but miss the box visit no cell; rays through the box, from
// inside and outside it, along it and grazing its faces, find brute force's hits with every
// kernel.
TEST(OctreeTrace, RaysClippedToTheContentBoxMatchBruteForce) {
    std::mt19937 rng(8);
    scene::Group flat = test::randomSoup(rng, 400, 40);
    for (glm::vec3& v : flat.vertices) v.y *= 0.15f;
    for (scene::Sphere& s : flat.spheres) s.center.y *= 0.15f;
    auto file = test::compileGroup(flat);
    const fb::Octree& tree = *test::sceneOf(file).groups()->Get(0)->octree();
    ASSERT_TRUE(tree.built());
    ASSERT_TRUE(tree.content_min() && tree.content_max());
    const float top = tree.content_max()->y(), bottom = tree.content_min()->y();
    ASSERT_LT(top, tree.bounds_max()->y() - 0.5f) << "the cube reaches well above the content";
    Geometries g(test::sceneOf(file));
    // Above the content box, inside the cube, level and slanting away: no cell is visited.
    for (const SceneGeometry* geometry : {&g.octreeFast, &g.octreeSse2, &g.octreeScalar}) {
        for (glm::vec3 d : {glm::vec3(1, 0, 0), glm::normalize(glm::vec3(1, 0.2f, -1))}) {
            Hit h;
            TraceCounters c;
            EXPECT_FALSE(
                geometry->intersect({glm::vec3(-1.5f, top + 0.3f, 0.1f), d}, 0.0f, kInf, {}, h, c));
            EXPECT_EQ(c.nodeVisits, 0u) << "a ray that misses the content box walks no cell";
        }
    }
    uint64_t hits = 0;
    expectSameHits(
        {&g.bruteScalar, &g.octreeFast, &g.octreeSse2, &g.octreeScalar}, 200'000 / kScale,
        [&](size_t i, std::mt19937& r) {
            glm::vec3 o = test::randomInBox(r, glm::vec3(-2.5f), glm::vec3(2.5f));
            if (i % 4 == 1) o.y = i % 8 == 1 ? top : bottom; // in a face of the box
            glm::vec3 target =
                test::randomInBox(r, glm::vec3(-1.2f, bottom, -1.2f), glm::vec3(1.2f, top, 1.2f));
            if (i % 4 == 2) target.y = o.y = top; // along the top face
            glm::vec3 d = target - o;
            float l = glm::length(d);
            return Ray{o, l > 0 ? d / l : glm::vec3(0, 0, 1)};
        },
        &hits);
    EXPECT_GT(hits, 200'000u / kScale / 4) << "of the rays hit something";
}

// DEPTH 0 (one leaf) and MINOBJECTS (no octree at all) still trace the same hits.
TEST(OctreeTrace, UnbuiltOctreeTracesEveryPrimitive) {
    std::mt19937 rng(7);
    scene::Group g = test::randomSoup(rng, 3, 2);
    auto file = test::compileGroup(g, 10);
    ASSERT_FALSE(test::sceneOf(file).groups()->Get(0)->octree()->built());
    Geometries geo(test::sceneOf(file));
    expectSameHits(
        {&geo.bruteScalar, &geo.octreeFast, &geo.octreeScalar}, 20'000,
        [](size_t, std::mt19937& r) {
            return Ray{test::randomInBox(r, glm::vec3(-2), glm::vec3(2)), test::randomDirection(r)};
        });
}

} // namespace
} // namespace rs
