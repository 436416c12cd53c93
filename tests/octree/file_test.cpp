// The octree in the scene file: DEPTH and MINOBJECTS through the compiler, the statistics
// rsdump prints, and validation: a corrupt octree is refused with a message or traced without
// reading out of bounds, looping or overflowing the stack (this test also runs under ASan and
// UBSan).
#include "octree/octree.h"
#include "octree_scenes.h"
#include "render/geometry.h"
#include "sceneio/octree_stats.h"
#include "test_support.h"

#include <array>
#include <cmath>
#include <cstring>
#include <glm/glm.hpp>
#include <gtest/gtest.h>
#include <random>
#include <sstream>

namespace rs {
namespace {

// A scene file with one triangle and one sphere and the octree given as raw cells.
// The content box is stored when `content` is given.
std::vector<uint8_t> rawFile(const std::vector<fb::OctreeCell>& cells,
                             const std::vector<uint32_t>& refs,
                             const std::vector<uint16_t>& shortRefs = {},
                             const std::array<fb::Vec3, 2>* content = nullptr) {
    flatbuffers::FlatBufferBuilder fbb;
    fb::Vec3 one(1, 1, 1), zero(0, 0, 0);
    std::vector<flatbuffers::Offset<fb::Surface>> surfaces = {
        fb::CreateSurface(fbb, fbb.CreateString("s"), &one, &one, &one, &zero, &one, &zero, &zero)};
    std::vector<fb::Sphere> spheres = {fb::Sphere(fb::Vec3(0.5f, 0.5f, 0.5f), 0.25f, 0)};
    std::vector<fb::Vec3> vertices = {fb::Vec3(0, 0, 0), fb::Vec3(1, 0, 0), fb::Vec3(0, 1, 1)};
    std::vector<fb::Triangle> triangles = {fb::Triangle(0, 1, 2, 0)};
    fb::Vec3 lo(-0.5f, -0.5f, -0.5f), hi(1.5f, 1.5f, 1.5f);
    auto octree = fb::CreateOctree(fbb, true, octree::kMaxDepth, octree::kMaxDepth, &lo, &hi,
                                   fbb.CreateVector(refs), fbb.CreateVectorOfStructs(cells), true,
                                   fbb.CreateVector(shortRefs), content ? &(*content)[0] : nullptr,
                                   content ? &(*content)[1] : nullptr);
    std::vector<flatbuffers::Offset<fb::Group>> groups = {fb::CreateGroup(
        fbb, fbb.CreateVectorOfStructs(spheres), fbb.CreateVectorOfStructs(vertices), 0,
        fbb.CreateVectorOfStructs(triangles), octree)};
    std::vector<flatbuffers::Offset<fb::Scene>> scenes = {
        fb::CreateScene(fbb, fbb.CreateVector(surfaces), 0, 0, fbb.CreateVector(groups))};
    auto root = fb::CreateSceneFile(fbb, sceneio::kFormatVersion, fbb.CreateString("test"),
                                    fbb.CreateString("raw"), fbb.CreateVector(scenes));
    fb::FinishSceneFileBuffer(fbb, root);
    return {fbb.GetBufferPointer(), fbb.GetBufferPointer() + fbb.GetSize()};
}

// A chain of inner cells, each with one child (child 0 = the lower corner), ending in a leaf
// that holds both primitives.
std::vector<fb::OctreeCell> chain(uint32_t depth) {
    std::vector<fb::OctreeCell> cells;
    for (uint32_t i = 0; i < depth; ++i) cells.emplace_back(i + 1, octree::kInner | 1u);
    cells.emplace_back(0, 2);
    return cells;
}

// Rays from random points and from the root's lower corner (where chain() puts its leaf) to
// random points of the triangle.
size_t traceSome(const sceneio::SceneFile& file, int rays) {
    render::SceneGeometry g(*file.root().scenes()->Get(0));
    render::SceneGeometry scalar(*file.root().scenes()->Get(0), {true, render::Kernels::Portable});
    std::mt19937 rng(1);
    size_t hits = 0;
    for (int i = 0; i < rays; ++i) {
        glm::vec3 o =
            i % 2 ? glm::vec3(-0.5f) : test::randomInBox(rng, glm::vec3(-1), glm::vec3(2));
        float a = std::uniform_real_distribution<float>(0.0f, 0.5f)(rng);
        glm::vec3 target = glm::vec3(0) + a * glm::vec3(1, 0, 0) + a * glm::vec3(0, 1, 1);
        render::Ray r{o, glm::normalize(target - o)};
        render::Hit h;
        render::TraceCounters c;
        hits += g.intersect(r, 0.0f, INFINITY, {}, h, c);
        hits += scalar.intersect(r, 0.0f, INFINITY, {}, h, c);
        hits += g.occluded(r, 0.0f, INFINITY, {}, {}, c) == render::Occlusion::Blocked;
    }
    return hits;
}

TEST(OctreeFile, ValidTreesUpToTheDepthLimitLoadAndTrace) {
    auto file =
        sceneio::SceneFile::fromBuffer(rawFile(chain(octree::kMaxDepth), {0, 1}), "raw.rsb");
    ASSERT_TRUE(file) << file.error().message;
    EXPECT_GT(traceSome(*file, 2000), 0u);
    auto leafOnly =
        sceneio::SceneFile::fromBuffer(rawFile({fb::OctreeCell(0, 2)}, {0, 1}), "raw.rsb");
    ASSERT_TRUE(leafOnly) << leafOnly.error().message;
    EXPECT_GT(traceSome(*leafOnly, 2000), 0u);
    // A short leaf: values 0 and 1 from base 0 are the sphere and the triangle. From base 1
    // they are the triangle and no primitive. The list is followed by the array's padding.
    for (uint32_t base : {0u, 1u}) {
        auto shortLeaf = sceneio::SceneFile::fromBuffer(
            rawFile({fb::OctreeCell(0, octree::kShort | base << 6 | 2u)}, {},
                    {0, 1, 0, 0, 0, 0, 0, 0, 0}),
            "raw.rsb");
        ASSERT_TRUE(shortLeaf) << shortLeaf.error().message;
        size_t full = traceSome(*leafOnly, 2000), got = traceSome(*shortLeaf, 2000);
        if (base == 0)
            EXPECT_EQ(got, full);
        else
            EXPECT_LT(got, full) << "the sphere is not in the leaf";
        EXPECT_GT(got, 0u);
    }
}

// The file is opened without reading the cells and references; the walk checks them. Trees
// that would loop, overflow the stack or read out of bounds are traced safely, and what they
// reach still comes out right.
TEST(OctreeFile, CorruptTreesAreTracedSafely) {
    struct Corrupt {
        std::vector<fb::OctreeCell> cells;
        std::vector<uint32_t> refs;
        std::vector<uint16_t> shortRefs = {};
    };
    const uint32_t kShort = octree::kShort;
    const std::vector<uint16_t> padded = {0, 1, 0, 0, 0, 0, 0, 0, 0};
    std::vector<Corrupt> corrupt = {
        {chain(octree::kMaxDepth + 4), {0, 1}},                // too deep
        {{fb::OctreeCell(0, octree::kInner | 0xFFu)}, {0, 1}}, // its own children
        {{fb::OctreeCell(1, octree::kInner | 3u), fb::OctreeCell(0, 2)},
         {0, 1}},                                                            // one of two stored
        {{fb::OctreeCell(1, octree::kInner), fb::OctreeCell(0, 2)}, {0, 1}}, // no children
        {{fb::OctreeCell(1, 2)}, {0, 1}},                                    // refs past the end
        {{fb::OctreeCell(0, 0xFFFFFFF)}, {0, 1}},
        {{fb::OctreeCell(0, 2)}, {0, 7}}, // no primitive 7
        {{fb::OctreeCell(0xFFFFFFF0u, octree::kInner | 0xFFu)}, {}},
        {{fb::OctreeCell(2, kShort | 2u)}, {}, padded},      // short list past the end
        {{fb::OctreeCell(0, kShort | 2u)}, {}, {0, 1}},      // without the padding
        {{fb::OctreeCell(0, kShort | 63u)}, {0, 1}, padded}, // longer than stored
        {{fb::OctreeCell(0xFFFFFFFFu, kShort | 1u)}, {}, padded},
        {{fb::OctreeCell(0, kShort | 0xFFFFFFu << 6 | 2u)}, {}, padded},     // no such primitives
        {{fb::OctreeCell(0, kShort | 2u)}, {}, {1, 0, 0, 0, 0, 0, 0, 0, 0}}, // out of order
        {{fb::OctreeCell(0, kShort | 2u)}, {}, {0xFFFF, 0xFFFF, 0, 0, 0, 0, 0, 0, 0}},
        {{fb::OctreeCell(0, kShort | 0u)}, {}, padded}, // empty
    };
    for (size_t i = 0; i < corrupt.size(); ++i) {
        auto file = sceneio::SceneFile::fromBuffer(
            rawFile(corrupt[i].cells, corrupt[i].refs, corrupt[i].shortRefs), "raw.rsb");
        ASSERT_TRUE(file) << i << ": " << file.error().message;
        traceSome(*file, 500);
    }
    // A chain deeper than the limit ends where the walk stops descending: its leaf is never met.
    auto deep =
        sceneio::SceneFile::fromBuffer(rawFile(chain(octree::kMaxDepth + 1), {0, 1}), "raw.rsb");
    ASSERT_TRUE(deep);
    EXPECT_EQ(traceSome(*deep, 500), 0u);
    auto noRoot = sceneio::SceneFile::fromBuffer(rawFile({}, {}), "raw.rsb");
    ASSERT_FALSE(noRoot);
    EXPECT_NE(noRoot.error().message.find("no root"), std::string::npos);
}

// The content box must be finite, ordered and inside the root cube; a file without one (as
// written before it existed) traces the whole cube, and one with it the same hits.
TEST(OctreeFile, TheContentBoxIsCheckedWhenTheFileOpens) {
    const float nan = std::nanf("");
    using Box = std::array<fb::Vec3, 2>;
    const Box good = {fb::Vec3(0, 0, 0), fb::Vec3(1, 1, 1)};
    for (const Box& bad : {Box{fb::Vec3(0, 0, 0), fb::Vec3(1, nan, 1)},
                           Box{fb::Vec3(0, 1, 0), fb::Vec3(1, 0.5f, 1)},    // inverted
                           Box{fb::Vec3(0, 0, -0.6f), fb::Vec3(1, 1, 1)},   // below the cube
                           Box{fb::Vec3(0, 0, 0), fb::Vec3(1, 1.6f, 1)}}) { // above it
        auto file = sceneio::SceneFile::fromBuffer(
            rawFile({fb::OctreeCell(0, 2)}, {0, 1}, {}, &bad), "raw.rsb");
        ASSERT_FALSE(file);
        EXPECT_NE(file.error().message.find("content box"), std::string::npos)
            << file.error().message;
    }
    // The box holds both primitives exactly and a quarter of the cube's area, so rays are
    // clipped to it.
    auto without =
        sceneio::SceneFile::fromBuffer(rawFile({fb::OctreeCell(0, 2)}, {0, 1}), "raw.rsb");
    auto with = sceneio::SceneFile::fromBuffer(rawFile({fb::OctreeCell(0, 2)}, {0, 1}, {}, &good),
                                               "raw.rsb");
    ASSERT_TRUE(without && with);
    size_t hits = traceSome(*without, 2000);
    EXPECT_GT(hits, 0u);
    EXPECT_EQ(traceSome(*with, 2000), hits);
}

// Every byte of the cells and references of a compiled mesh flipped in turn: refused, or
// traced safely. A closed mesh keeps 32-bit lists; a soup of big crossing triangles needs too
// many references for the budget and gets 16-bit lists (sceneio's writer).
TEST(OctreeFile, EveryByteFlipInTheOctreeIsRefusedOrTracedSafely) {
    scene::Group mesh = test::tessellatedSphere(6, 10, glm::vec3(0), 1.0f);
    mesh.spheres.push_back({glm::vec3(0.2f), 0.3f, 0});
    std::mt19937 rng(8);
    scene::Group soup = test::randomSoup(rng, 30, 5);
    for (bool shortLists : {false, true}) {
        SCOPED_TRACE(shortLists ? "16-bit lists" : "32-bit lists");
        sceneio::SceneFile file = test::compileGroup(shortLists ? soup : mesh);
        const fb::Octree& o = *test::sceneOf(file).groups()->Get(0)->octree();
        ASSERT_TRUE(o.built());
        ASSERT_GT(o.cells()->size(), 8u);
        ASSERT_EQ(o.short_refs()->size() > 0, shortLists);
        std::vector<uint8_t> bytes(file.bytes().begin(), file.bytes().end());
        auto offset = [&](const void* p) {
            return size_t(static_cast<const uint8_t*>(p) - file.bytes().data());
        };
        std::vector<std::pair<size_t, size_t>> ranges = {
            {offset(o.cells()->Data()), o.cells()->size() * sizeof(fb::OctreeCell)},
            {offset(o.refs()->Data()), o.refs()->size() * 4},
            {offset(o.short_refs()->Data()), o.short_refs()->size() * 2},
            {offset(o.bounds_min()), 24}};
        size_t refused = 0, traced = 0;
        for (auto [start, length] : ranges)
            for (size_t i = start; i < start + length; ++i) {
                std::vector<uint8_t> flipped = bytes;
                flipped[i] ^= 0xFF;
                auto mutant = sceneio::SceneFile::fromBuffer(std::move(flipped), "mutant.rsb");
                if (!mutant) {
                    EXPECT_FALSE(mutant.error().message.empty());
                    ++refused;
                    continue;
                }
                traceSome(*mutant, 20);
                ++traced;
            }
        EXPECT_GT(refused, 0u) << "flipped bounds";
        EXPECT_GT(traced, 0u);
    }
}

TEST(OctreeFile, StatisticsDescribeTheTree) {
    sceneio::SceneFile file =
        test::compileGroup(test::tessellatedSphere(64, 128, glm::vec3(0), 1.0f));
    auto stats = sceneio::octreeStats(file.root());
    ASSERT_EQ(stats.size(), 1u);
    const sceneio::OctreeStats& s = stats[0];
    EXPECT_TRUE(s.built);
    EXPECT_TRUE(s.depthChosen);
    EXPECT_EQ(s.maxDepth, octree::kMaxDepth);
    EXPECT_GT(s.depth, 3u);
    EXPECT_EQ(s.triangles, 64u * 128u * 2u - 2u * 128u);
    EXPECT_EQ(s.innerCells + s.leaves, s.cells);
    EXPECT_GE(s.refsPerPrimitive, 1.0);
    EXPECT_LE(s.storedRefs, s.refs) << "a shared list is stored once";
    EXPECT_GE(s.storedRefs, s.triangles) << "every triangle is in some leaf";
    EXPECT_EQ(s.shortRefs, 0u) << "within the budget: 32-bit lists";
    EXPECT_LT(s.bytesPerTriangle, 48.0) << [&] {
        std::ostringstream o;
        sceneio::printOctreeStats(file.root(), o);
        return o.str();
    }();
    std::ostringstream text;
    sceneio::printOctreeStats(file.root(), text);
    EXPECT_NE(text.str().find("depth: " + std::to_string(s.depth) + " (chosen by cost, cap 16)"),
              std::string::npos)
        << text.str();
    EXPECT_NE(text.str().find("per triangle"), std::string::npos);
    // A sphere's box is nearly its cube: rays are not clipped to it.
    EXPECT_TRUE(s.content);
    EXPECT_GT(s.contentArea, 0.9);
    EXPECT_LT(s.contentArea, 1.0);
    EXPECT_FALSE(s.clipped);
    EXPECT_NE(text.str().find("content box: "), std::string::npos) << text.str();
    EXPECT_NE(text.str().find("too close to the cube to clip rays"), std::string::npos);
    // A flat one is clipped.
    scene::Group flat = test::tessellatedSphere(16, 32, glm::vec3(0), 1.0f);
    for (glm::vec3& v : flat.vertices) v.y *= 0.1f;
    sceneio::SceneFile disc = test::compileGroup(flat);
    const sceneio::OctreeStats flatStats = sceneio::octreeStats(disc.root()).at(0);
    EXPECT_TRUE(flatStats.clipped);
    EXPECT_NEAR(flatStats.contentArea, (1.0 + 0.1 + 0.1) / 3.0, 0.01);
    std::ostringstream flatText;
    sceneio::printOctreeStats(disc.root(), flatText);
    EXPECT_NE(flatText.str().find("rays are clipped to it"), std::string::npos) << flatText.str();
}

// A group whose geometry would take more than 48 bytes per primitive with 32-bit lists gets
// 16-bit lists, and the statistics count them at two bytes.
TEST(OctreeFile, GroupsOverTheBudgetStoreSixteenBitLists) {
    std::mt19937 rng(9);
    scene::Group soup = test::randomSoup(rng, 2000, 0);
    sceneio::SceneFile file = test::compileGroup(soup);
    const fb::Group& g = *test::sceneOf(file).groups()->Get(0);
    const fb::Octree& o = *g.octree();
    auto stats = sceneio::octreeStats(file.root());
    ASSERT_EQ(stats.size(), 1u);
    const sceneio::OctreeStats& s = stats[0];
    EXPECT_GT(s.shortRefs, s.storedRefs * 9 / 10) << "nearly every list fits 16 bits";
    EXPECT_EQ(s.shortRefs + octree::kShortPadding, o.short_refs()->size()) << "and the padding";
    EXPECT_EQ(s.storedRefs, s.shortRefs + o.refs()->size());
    uint64_t bytes = g.vertices()->size() * 12 + g.triangles()->size() * 16 +
                     o.cells()->size() * 8 + o.refs()->size() * 4 + o.short_refs()->size() * 2;
    EXPECT_EQ(s.geometryBytes, bytes);
    uint64_t withWideLists = bytes + s.shortRefs * 2 - octree::kShortPadding * 2;
    EXPECT_GT(withWideLists, 48u * s.triangles) << "32-bit lists would exceed the budget";
    std::ostringstream text;
    sceneio::printOctreeStats(file.root(), text);
    EXPECT_NE(text.str().find(std::to_string(s.shortRefs) + " of them in 16 bits"),
              std::string::npos)
        << text.str();
}

std::string triangles(int n) {
    std::string s;
    for (int i = 0; i < n; ++i) {
        float x = float(i % 10), y = float(i / 10);
        s += "TRIANGLE s <" + std::to_string(x) + "," + std::to_string(y) + ",0> <" +
             std::to_string(x + 1) + "," + std::to_string(y) + ",0> <" + std::to_string(x) + "," +
             std::to_string(y + 1) + ",1>\n";
    }
    return s;
}

TEST(OctreeFile, MinObjectsAndDepthComeFromTheScript) {
    std::string head = "NEWSURFACE s\n" + triangles(60);
    std::string errors;
    auto chosen = test::compile(head + "STARTRENDER\n", &errors);
    ASSERT_TRUE(chosen) << errors;
    const fb::Octree& c = *test::sceneOf(*chosen).groups()->Get(0)->octree();
    EXPECT_TRUE(c.built());
    auto few = test::compile(head + "STARTRENDER MINOBJECTS 60\n", &errors);
    ASSERT_TRUE(few) << errors;
    EXPECT_FALSE(test::sceneOf(*few).groups()->Get(0)->octree()->built());
    EXPECT_TRUE(c.depth_chosen());
    EXPECT_EQ(c.max_depth(), octree::kMaxDepth);
    auto capped = test::compile(head + "STARTRENDER DEPTH 1\n", &errors);
    ASSERT_TRUE(capped) << errors;
    const fb::Octree& d = *test::sceneOf(*capped).groups()->Get(0)->octree();
    EXPECT_FALSE(d.depth_chosen());
    EXPECT_EQ(d.max_depth(), 1u);
    EXPECT_LE(d.depth(), 1u);
}

// Importers such as NFF's give every polygon its own corners; the file stores each place once,
// and a corner only where its normal also agrees when smooth triangles use it.
TEST(OctreeFile, RepeatedCornersAreStoredOnce) {
    auto corner = [](const fb::Group& g, const fb::Triangle& t, int k) {
        const fb::Vec3& v = *g.vertices()->Get(k == 0 ? t.v0() : k == 1 ? t.v1() : t.v2());
        return glm::vec3(v.x(), v.y(), v.z());
    };
    // Two quads of two triangles each, every triangle with its own three corners; the second
    // quad is smooth, and its shared corner at (1, 1) has a different normal in each triangle.
    scene::Group g;
    const glm::vec3 quad[2][3] = {{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}},
                                  {{0, 0, 0}, {1, 1, 0}, {0, 1, 0}}};
    for (int q = 0; q < 2; ++q)
        for (int t = 0; t < 2; ++t) {
            uint32_t base = uint32_t(g.vertices.size());
            for (int k = 0; k < 3; ++k) {
                g.vertices.push_back(quad[t][k] + glm::vec3(0, 0, 2.0f * q));
                glm::vec3 n(0, 0, 1);
                if (q == 1 && quad[t][k] == glm::vec3(1, 1, 0))
                    n = glm::normalize(glm::vec3(t, 0, 1));
                g.normals.push_back(n);
            }
            g.triangles.push_back({{base, base + 1, base + 2}, 0, q == 1});
        }
    auto file = test::compileGroup(g, 100);
    const fb::Group& stored = *test::sceneOf(file).groups()->Get(0);
    // Flat quad: 4 places. Smooth quad: 4 places, one of them twice for its two normals.
    EXPECT_EQ(stored.vertices()->size(), 9u);
    ASSERT_EQ(stored.triangles()->size(), 4u);
    ASSERT_EQ(stored.normals()->size(), stored.vertices()->size());
    for (uint32_t i = 0; i < 4; ++i) {
        const fb::Triangle& t = *stored.triangles()->Get(i);
        for (int k = 0; k < 3; ++k) {
            EXPECT_EQ(corner(stored, t, k), g.vertices[3 * i + k]) << "triangle " << i;
            uint32_t v = k == 0 ? t.v0() : k == 1 ? t.v1() : t.v2();
            const fb::Vec3& n = *stored.normals()->Get(v);
            EXPECT_EQ(glm::vec3(n.x(), n.y(), n.z()), g.normals[3 * i + k]) << "triangle " << i;
        }
    }
    // The triangles of a quad share their diagonal's corners, so a ray through the diagonal
    // finds one of them.
    render::SceneGeometry geo(test::sceneOf(file));
    render::Hit h;
    render::TraceCounters c;
    EXPECT_TRUE(geo.intersect({{0.5f, 0.5f, -1.0f}, {0, 0, 1}}, 0.0f, INFINITY, {}, h, c));
    EXPECT_FLOAT_EQ(h.t, 1.0f);
}

} // namespace
} // namespace rs
