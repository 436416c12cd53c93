// The octree builder: RayStorm's MINOBJECTS and DEPTH, a depth that follows the scene, a
// primitive in every cell it touches, the layout the scene file promises, determinism.
#include "octree/octree.h"
#include "octree_scenes.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <functional>
#include <glm/glm.hpp>
#include <gtest/gtest.h>
#include <map>
#include <random>

namespace rs {
namespace {

struct Soup {
    std::vector<octree::Sphere> spheres;
    std::vector<glm::vec3> vertices;
    std::vector<std::array<uint32_t, 3>> triangles;
    octree::Input input() const { return {spheres, vertices, triangles}; }
};

Soup fromGroup(const scene::Group& g) {
    Soup s;
    for (const auto& sp : g.spheres) s.spheres.push_back({sp.center, sp.radius});
    s.vertices = g.vertices;
    for (const auto& t : g.triangles) s.triangles.push_back(t.v);
    return s;
}

octree::Options capped(uint32_t depth, uint32_t minObjects = 3) {
    octree::Options o;
    o.maxDepth = depth;
    o.minObjects = minObjects;
    o.depthChosen = false;
    return o;
}

// The references of a leaf, decoded from whichever array holds them.
std::vector<uint32_t> refsOf(const octree::Octree& t, const octree::Cell& leaf) {
    std::vector<uint32_t> list;
    EXPECT_TRUE(octree::leafRefs(t, leaf, list)) << "a leaf's list lies in the arrays";
    return list;
}

size_t storedRefs(const octree::Octree& t) {
    return t.refs.size() + (t.shortRefs.empty() ? 0 : t.shortRefs.size() - octree::kShortPadding);
}

// Visits every cell with its box and depth.
void walk(const octree::Octree& t,
          const std::function<void(uint32_t, const octree::Box&, uint32_t)>& f, uint32_t cell = 0,
          octree::Box box = {}, uint32_t depth = 0) {
    if (cell == 0 && depth == 0) box = t.bounds;
    f(cell, box, depth);
    const octree::Cell& c = t.cells[cell];
    if (!octree::isInner(c.info)) return;
    uint32_t mask = c.info & 0xFF;
    for (uint32_t child = 0; child < 8; ++child)
        if (mask & (1u << child))
            walk(t, f, c.first + octree::childSlot(mask, child), octree::childBox(box, child),
                 depth + 1);
}

// The content box is the union of the primitives' boxes, exactly, and lies in the root cube.
TEST(OctreeBuild, TheContentBoxIsTheUnionOfThePrimitives) {
    std::mt19937 rng(21);
    scene::Group g = test::randomSoup(rng, 200, 20);
    for (glm::vec3& v : g.vertices) v = v * glm::vec3(3.0f, 0.5f, 1.0f) + glm::vec3(10, 0, -4);
    for (scene::Sphere& s : g.spheres)
        s.center = s.center * glm::vec3(3.0f, 0.5f, 1.0f) + glm::vec3(10, 0, -4);
    Soup soup = fromGroup(g);
    glm::vec3 lo(INFINITY), hi(-INFINITY);
    for (const glm::vec3& v : soup.vertices) lo = glm::min(lo, v), hi = glm::max(hi, v);
    for (const octree::Sphere& s : soup.spheres)
        lo = glm::min(lo, s.center - s.radius), hi = glm::max(hi, s.center + s.radius);
    octree::Octree t = octree::build(soup.input(), octree::Options{});
    ASSERT_TRUE(t.built);
    for (int a = 0; a < 3; ++a) {
        EXPECT_EQ(t.content.lo[a], lo[a]) << "axis " << a;
        EXPECT_EQ(t.content.hi[a], hi[a]) << "axis " << a;
        EXPECT_LT(t.bounds.lo[a], t.content.lo[a]);
        EXPECT_GT(t.bounds.hi[a], t.content.hi[a]);
    }
}

TEST(OctreeBuild, MinObjectsDecidesWhetherThereIsAnOctree) {
    std::mt19937 rng(1);
    Soup s = fromGroup(test::randomSoup(rng, 3, 0));
    EXPECT_FALSE(octree::build(s.input(), capped(3, 3)).built) << "3 primitives, MINOBJECTS 3";
    EXPECT_TRUE(octree::build(s.input(), capped(3, 2)).built);
    Soup one = fromGroup(test::randomSoup(rng, 1, 0));
    EXPECT_TRUE(octree::build(one.input(), capped(3, 0)).built);
    EXPECT_FALSE(octree::build(Soup{}.input(), capped(3, 0)).built);
}

TEST(OctreeBuild, DepthCapsTheTree) {
    scene::Group mesh = test::tessellatedSphere(64, 128, glm::vec3(0), 1.0f);
    Soup s = fromGroup(mesh);
    octree::Octree flat = octree::build(s.input(), capped(0));
    ASSERT_TRUE(flat.built);
    EXPECT_EQ(flat.cells.size(), 1u);
    EXPECT_EQ(flat.depth, 0u);
    EXPECT_EQ(flat.refs.size(), mesh.triangles.size()) << "too many for a short leaf";
    EXPECT_TRUE(flat.shortRefs.empty());
    for (uint32_t d : {1u, 2u, 3u, 10u}) {
        octree::Octree t = octree::build(s.input(), capped(d));
        EXPECT_LE(t.depth, d);
        EXPECT_EQ(t.maxDepth, d);
        EXPECT_FALSE(t.depthChosen);
    }
    octree::Options chosen;
    octree::Octree deep = octree::build(s.input(), chosen);
    EXPECT_TRUE(deep.depthChosen);
    EXPECT_EQ(deep.maxDepth, octree::kMaxDepth);
    EXPECT_GT(deep.depth, 3u) << "16k triangles are worth more than RayStorm's default depth";
    EXPECT_LE(deep.depth, octree::kMaxDepth);
    EXPECT_LT(double(storedRefs(deep)) / mesh.triangles.size(), 4.5) << "references per triangle";
}

// Where splitting cannot separate the primitives (every triangle crosses the whole scene) the
// cost estimate keeps one leaf; a small dense cluster in a big empty scene gets deep cells
// there only.
TEST(OctreeBuild, TheDepthFollowsTheScene) {
    Soup crossing;
    std::mt19937 rng(2);
    for (int i = 0; i < 40; ++i) {
        uint32_t b = uint32_t(crossing.vertices.size());
        glm::vec3 d = test::randomDirection(rng);
        crossing.vertices.insert(crossing.vertices.end(),
                                 {-10.0f * d, 10.0f * d + 0.01f * test::randomDirection(rng),
                                  0.5f * test::randomDirection(rng)});
        crossing.triangles.push_back({b, b + 1, b + 2});
    }
    octree::Octree t = octree::build(crossing.input(), octree::Options{});
    EXPECT_LE(t.depth, 1u) << "splitting 40 triangles through one point does not pay";

    scene::Group cluster = test::tessellatedSphere(32, 64, glm::vec3(9.0f), 0.05f);
    cluster.spheres.push_back({glm::vec3(-10.0f), 0.5f, 0});
    Soup c = fromGroup(cluster);
    octree::Octree ct = octree::build(c.input(), octree::Options{});
    EXPECT_GE(ct.depth, 8u);
    size_t leaves = 0;
    walk(ct, [&](uint32_t cell, const octree::Box&, uint32_t) {
        leaves += !octree::isInner(ct.cells[cell].info);
    });
    EXPECT_LT(leaves, 4 * cluster.triangles.size()) << "empty space is not subdivided";
}

// Every point of every triangle and sphere lies in a leaf that lists it: sample points, walk down
// to the leaf holding each, and look for the primitive there.
TEST(OctreeBuild, EveryPrimitiveIsInEveryLeafItTouches) {
    std::mt19937 rng(3);
    scene::Group g = test::randomSoup(rng, 300, 30);
    // Triangles lying exactly in axis planes, where a bounding-box test is exact and rounding is
    // not.
    for (int i = 0; i < 30; ++i) {
        uint32_t b = uint32_t(g.vertices.size());
        glm::vec3 p = test::randomInBox(rng, glm::vec3(-1), glm::vec3(1));
        g.vertices.insert(g.vertices.end(),
                          {p, p + glm::vec3(0.3f, 0.0f, 0.1f), p + glm::vec3(0.1f, 0.0f, 0.4f)});
        g.triangles.push_back({{b, b + 1, b + 2}, 0, false});
    }
    Soup s = fromGroup(g);
    octree::Octree t = octree::build(s.input(), octree::Options{});
    ASSERT_GE(t.depth, 3u);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    size_t missing = 0, samples = 0;
    auto check = [&](glm::vec3 p, uint32_t ref) {
        ++samples;
        uint32_t cell = 0;
        octree::Box box = t.bounds;
        while (octree::isInner(t.cells[cell].info)) {
            uint32_t child = 0;
            for (int a = 0; a < 3; ++a)
                if (p[a] >= octree::midpoint(box.lo[a], box.hi[a])) child |= 1u << a;
            uint32_t mask = t.cells[cell].info & 0xFF;
            if (!(mask & (1u << child))) {
                ++missing; // the point is in a cell stored as empty
                return;
            }
            cell = t.cells[cell].first + octree::childSlot(mask, child);
            box = octree::childBox(box, child);
        }
        std::vector<uint32_t> list = refsOf(t, t.cells[cell]);
        if (!std::binary_search(list.begin(), list.end(), ref)) ++missing;
    };
    uint32_t spheres = uint32_t(s.spheres.size());
    for (uint32_t i = 0; i < s.triangles.size(); ++i) {
        const auto& tri = s.triangles[i];
        for (int k = 0; k < 200; ++k) {
            float a = u(rng), b = u(rng);
            if (a + b > 1) a = 1 - a, b = 1 - b;
            glm::vec3 p0 = s.vertices[tri[0]], p1 = s.vertices[tri[1]], p2 = s.vertices[tri[2]];
            check(p0 + a * (p1 - p0) + b * (p2 - p0), spheres + i);
        }
        for (int k = 0; k < 3; ++k) check(s.vertices[tri[k]], spheres + i);
    }
    for (uint32_t i = 0; i < spheres; ++i)
        for (int k = 0; k < 200; ++k)
            check(s.spheres[i].center + s.spheres[i].radius * test::randomDirection(rng), i);
    EXPECT_EQ(missing, 0u) << "of " << samples << " sample points";
}

// Leaves that hold the same references point at one stored list, and nothing else is stored:
// two big triangles through a scene whose detail is in one corner leave many cells holding
// just them.
TEST(OctreeBuild, LeavesWithTheSameReferencesShareOneList) {
    scene::Group g = test::tessellatedSphere(16, 32, glm::vec3(9.0f), 0.5f);
    g.spheres.push_back({glm::vec3(-10.0f), 0.5f, 0});
    uint32_t b = uint32_t(g.vertices.size());
    g.vertices.insert(g.vertices.end(),
                      {glm::vec3(-10, -10, 0), glm::vec3(10, -10, 0.5f), glm::vec3(0, 10, 0.2f),
                       glm::vec3(-10, 0, -10), glm::vec3(10, 0.3f, -10), glm::vec3(0, 0.1f, 10)});
    g.triangles.push_back({{b, b + 1, b + 2}, 0, false});
    g.triangles.push_back({{b + 3, b + 4, b + 5}, 0, false});
    Soup s = fromGroup(g);
    octree::Octree t = octree::build(s.input(), octree::Options{});
    ASSERT_TRUE(t.built);
    std::map<std::vector<uint32_t>, std::pair<uint32_t, uint32_t>> placed;
    std::vector<bool> used(t.refs.size(), false), usedShort(t.shortRefs.size(), false);
    size_t held = 0, shared = 0;
    for (const octree::Cell& c : t.cells) {
        if (octree::isInner(c.info)) continue;
        std::vector<uint32_t> list = refsOf(t, c);
        auto [it, fresh] = placed.emplace(list, std::pair(c.first, c.info));
        EXPECT_EQ(it->second, std::pair(c.first, c.info)) << "an equal list is stored twice";
        shared += !fresh;
        held += list.size();
        std::vector<bool>& marks = octree::isShortLeaf(c.info) ? usedShort : used;
        for (uint32_t i = 0; i < list.size(); ++i) marks[c.first + i] = true;
    }
    EXPECT_EQ(std::count(used.begin(), used.end(), false), 0) << "references no leaf holds";
    EXPECT_EQ(std::count(usedShort.begin(), usedShort.end(), false), 0);
    EXPECT_GT(shared, 3u) << "leaves beside the big triangles hold only them";
    size_t distinct = 0;
    for (const auto& [list, first] : placed) distinct += list.size();
    EXPECT_EQ(storedRefs(t), distinct);
    EXPECT_LT(storedRefs(t), held);
}

// shortenLists stores a leaf's list in 16 bits where it fits (at most 63 references within
// 2^16 of the first) and leaves it in 32 bits otherwise; every leaf still holds exactly its
// references, and leaves that shared a list still share one. Two clusters of triangles 70 000
// apart in number share cells with some spheres and with each other: the leaves holding
// both need 32 bits.
TEST(OctreeBuild, ShortenedListsHoldTheSameReferences) {
    Soup s;
    for (int i = 0; i < 100; ++i) s.spheres.push_back({glm::vec3(0.01f * i, 0.0f, 0.0f), 0.02f});
    std::mt19937 rng(6);
    auto cluster = [&](glm::vec3 centre, int count) {
        for (int i = 0; i < count; ++i) {
            uint32_t b = uint32_t(s.vertices.size());
            glm::vec3 p = centre + test::randomInBox(rng, glm::vec3(-0.5f), glm::vec3(0.5f));
            s.vertices.insert(s.vertices.end(), {p, p + 0.01f * test::randomDirection(rng),
                                                 p + 0.01f * test::randomDirection(rng)});
            s.triangles.push_back({b, b + 1, b + 2});
        }
    };
    cluster(glm::vec3(0.5f, 0.0f, 0.0f), 1000);  // triangles 0..999, among the spheres
    cluster(glm::vec3(5.0f, 0.0f, 0.0f), 69000); // 1000..69999, on their own
    cluster(glm::vec3(0.5f, 0.0f, 0.0f), 1000);  // 70000..70999, with the first cluster
    octree::Octree t = octree::build(s.input(), octree::Options{});
    ASSERT_TRUE(t.built);
    ASSERT_TRUE(t.shortRefs.empty()) << "build stores 32-bit lists";
    octree::Octree shortened = t;
    octree::shortenLists(shortened);
    ASSERT_EQ(shortened.cells.size(), t.cells.size());
    size_t shortLeaves = 0, longLeaves = 0, mixedShort = 0;
    std::map<std::pair<uint32_t, uint32_t>, std::pair<uint32_t, uint32_t>> sharing;
    for (size_t i = 0; i < t.cells.size(); ++i) {
        const octree::Cell &before = t.cells[i], &after = shortened.cells[i];
        if (octree::isInner(before.info)) {
            EXPECT_EQ(after.first, before.first);
            EXPECT_EQ(after.info, before.info);
            continue;
        }
        std::vector<uint32_t> list = refsOf(t, before);
        EXPECT_EQ(refsOf(shortened, after), list) << "cell " << i;
        EXPECT_EQ(octree::leafCount(after.info), list.size());
        bool fits = list.size() <= octree::kShortMaxCount && list.back() - list.front() <= 0xFFFFu;
        EXPECT_EQ(octree::isShortLeaf(after.info), fits) << "cell " << i;
        if (fits) {
            ++shortLeaves;
            mixedShort += list.front() < 100 && list.back() >= 100;
        } else {
            ++longLeaves;
        }
        auto [it, fresh] = sharing.emplace(std::pair(before.first, before.info),
                                           std::pair(after.first, after.info));
        EXPECT_EQ(it->second, std::pair(after.first, after.info)) << "a shared list is split";
    }
    EXPECT_GT(shortLeaves, 1000u);
    EXPECT_GT(mixedShort, 3u) << "spheres and triangles in one short list";
    EXPECT_GT(longLeaves, 10u) << "triangles 70 000 apart in one leaf";
    EXPECT_EQ(storedRefs(shortened), t.refs.size()) << "nothing stored twice or dropped";
    ASSERT_GE(shortened.shortRefs.size(), octree::kShortPadding);
    EXPECT_TRUE(std::all_of(shortened.shortRefs.end() - octree::kShortPadding,
                            shortened.shortRefs.end(), [](uint16_t v) { return v == 0; }))
        << "the padding";
    EXPECT_LT(shortened.refs.size() * 4 + shortened.shortRefs.size() * 2, t.refs.size() * 3);
    octree::Octree again = shortened;
    octree::shortenLists(again);
    EXPECT_EQ(again.refs, shortened.refs) << "shortening twice changes nothing";
    EXPECT_EQ(again.shortRefs, shortened.shortRefs);
}

// A triangle that lies in a split plane, or touches one from one side, is kept out of the
// cells on the other side (its own side holds it), unless the scene lies far from the world
// origin, where the walk's widening no longer covers the rounding of the triangle test.
TEST(OctreeBuild, ATriangleTouchingASplitPlaneStaysOnItsSide) {
    for (float offset : {0.0f, 50.0f}) {
        SCOPED_TRACE("offset " + std::to_string(offset));
        scene::Group g = test::tessellatedSphere(24, 48, glm::vec3(0.5f + offset), 0.3f);
        g.spheres.push_back({glm::vec3(-1.0f + offset), 0.05f, 0});
        Soup s = fromGroup(g);
        octree::Box root = octree::build(s.input(), octree::Options{}).bounds;
        float mid = octree::midpoint(root.lo.x, root.hi.x), c = offset;
        uint32_t b = uint32_t(s.vertices.size()), first = uint32_t(s.triangles.size());
        s.vertices.insert(s.vertices.end(), {{mid, c - 0.5f, c - 0.5f},
                                             {mid, c + 0.5f, c - 0.4f},
                                             {mid, c, c + 0.5f},
                                             {mid - 0.3f, c - 0.5f, c},
                                             {mid - 0.3f, c + 0.5f, c + 0.2f},
                                             {mid + 0.3f, c - 0.5f, c},
                                             {mid + 0.3f, c + 0.5f, c + 0.2f}});
        s.triangles.push_back({b, b + 1, b + 2});     // in the plane x = mid
        s.triangles.push_back({b + 2, b + 3, b + 4}); // below it, touching it at a corner
        s.triangles.push_back({b + 2, b + 5, b + 6}); // above it, touching it at a corner
        octree::Octree t = octree::build(s.input(), octree::Options{});
        ASSERT_EQ(t.bounds.lo.x, root.lo.x) << "the added triangles lie inside the root";
        ASSERT_TRUE(octree::isInner(t.cells[0].info));
        uint32_t spheres = uint32_t(s.spheres.size());
        std::array<int, 3> below{}, above{};
        walk(t, [&](uint32_t cell, const octree::Box& box, uint32_t) {
            const octree::Cell& cl = t.cells[cell];
            if (octree::isInner(cl.info)) return;
            std::vector<uint32_t> list = refsOf(t, cl);
            for (uint32_t k = 0; k < 3; ++k) {
                uint32_t ref = spheres + first + k;
                if (!std::binary_search(list.begin(), list.end(), ref)) continue;
                (box.lo.x >= mid ? above : below)[k]++;
            }
        });
        EXPECT_GT(below[0], 0);
        EXPECT_GT(below[1], 0);
        EXPECT_GT(above[2], 0);
        if (offset == 0.0f) {
            EXPECT_EQ(above[0], 0) << "a triangle in the plane stays below it";
            EXPECT_EQ(above[1], 0);
            EXPECT_EQ(below[2], 0);
        } else {
            EXPECT_GT(above[0], 0) << "far from the origin every touching cell holds it";
            EXPECT_GT(above[1], 0);
            EXPECT_GT(below[2], 0);
        }
    }
}

TEST(OctreeBuild, LayoutIsWhatTheSceneFilePromises) {
    std::mt19937 rng(4);
    Soup s = fromGroup(test::randomSoup(rng, 2000, 100));
    octree::Octree t = octree::build(s.input(), octree::Options{});
    ASSERT_TRUE(t.built);
    for (int a = 0; a < 3; ++a)
        EXPECT_EQ(t.bounds.hi[a] - t.bounds.lo[a], t.bounds.hi[0] - t.bounds.lo[0]) << "a cube";
    uint32_t maxDepth = 0;
    std::vector<int> parents(t.cells.size(), 0);
    for (uint32_t i = 0; i < t.cells.size(); ++i) {
        const octree::Cell& c = t.cells[i];
        if (octree::isInner(c.info)) {
            uint32_t mask = c.info & 0xFF;
            ASSERT_NE(mask, 0u);
            ASSERT_GT(c.first, i) << "children come after their parent";
            for (uint32_t k = 0; k < octree::kBitCount[mask]; ++k) ++parents[c.first + k];
        } else {
            std::vector<uint32_t> list = refsOf(t, c);
            ASSERT_GE(list.size(), 1u) << "no empty leaves are stored";
            EXPECT_TRUE(std::is_sorted(list.begin(), list.end()));
        }
    }
    for (uint32_t i = 1; i < parents.size(); ++i) ASSERT_EQ(parents[i], 1) << "cell " << i;
    walk(t, [&](uint32_t, const octree::Box&, uint32_t d) { maxDepth = std::max(maxDepth, d); });
    EXPECT_EQ(maxDepth, t.depth);
}

TEST(OctreeBuild, BuildIsDeterministic) {
    std::mt19937 rng(5);
    Soup s = fromGroup(test::tessellatedSphere(128, 256, glm::vec3(0.5f), 3.0f));
    octree::Octree a = octree::build(s.input(), octree::Options{});
    octree::Octree b = octree::build(s.input(), octree::Options{});
    ASSERT_EQ(a.cells.size(), b.cells.size());
    EXPECT_EQ(0,
              std::memcmp(a.cells.data(), b.cells.data(), a.cells.size() * sizeof(octree::Cell)));
    EXPECT_EQ(a.refs, b.refs);
    EXPECT_EQ(a.shortRefs, b.shortRefs);
}

TEST(OctreeBuild, TriangleBoxTestIsExactOnTouchingAndSeparatedCases) {
    glm::dvec3 lo(0.0), hi(1.0);
    EXPECT_TRUE(octree::triangleTouchesBox({0.5f, 0.5f, 0.5f}, {2, 2, 2}, {2, 0, 2}, lo, hi));
    EXPECT_TRUE(octree::triangleTouchesBox({1, 0, 0}, {2, 0, 0}, {2, 1, 0}, lo, hi))
        << "touches an edge";
    EXPECT_TRUE(octree::triangleTouchesBox({-1, -1, 0.5f}, {3, -1, 0.5f}, {-1, 3, 0.5f}, lo, hi))
        << "plane through the box, no vertex inside";
    EXPECT_FALSE(octree::triangleTouchesBox({0.8f, 2, 0.5f}, {2, 0.8f, 0.5f}, {2, 2, 0.5f}, lo, hi))
        << "bounding boxes overlap, the triangle passes the corner";
    EXPECT_FALSE(octree::triangleTouchesBox({2.2f, 0.5f, 0.5f}, {0.5f, 2.2f, 0.5f},
                                            {0.5f, 0.5f, 2.2f}, lo, hi))
        << "its plane passes the corner";
}

} // namespace
} // namespace rs
