// Mutation: every truncation of a small valid file of each format, and a few thousand random
// byte changes (fixed seed), must give a clean error or a valid result — never a crash, a hang
// or an index out of range in what comes back.
#include "tddd_writer.h"
#include "test_support.h"

#include <chrono>
#include <random>

namespace rs::import::test {
namespace {

// A result that passes this is safe for the scene builder to walk.
void checkResult(const Expected<ImportedObject>& r, const std::string& name) {
    if (!r) {
        ASSERT_FALSE(r.error().message.empty());
        ASSERT_EQ(r.error().message.rfind(name, 0), 0u) << r.error().message;
        return;
    }
    for (const Mesh& m : r->meshes) {
        ASSERT_TRUE(m.normals.empty() || m.normals.size() == m.vertices.size());
        for (const glm::vec3& v : m.vertices) ASSERT_TRUE(std::isfinite(v.x + v.y + v.z));
        for (const Triangle& t : m.triangles) {
            for (uint32_t v : t.v) ASSERT_LT(v, m.vertices.size());
            ASSERT_LT(t.surface, r->surfaces.size());
        }
    }
    for (const Sphere& s : r->spheres) {
        ASSERT_LT(s.surface, r->surfaces.size());
        ASSERT_TRUE(std::isfinite(s.radius) && s.radius > 0);
    }
    for (const Plane& p : r->planes) ASSERT_LT(p.surface, r->surfaces.size());
    for (const ObjectNode& n : r->nodes) {
        ASSERT_LT(n.parent, int(r->nodes.size()));
        ASSERT_LT(n.mesh, int(r->meshes.size()));
    }
}

void mutate(const std::vector<uint8_t>& original, const std::string& name, uint32_t seed) {
    auto start = std::chrono::steady_clock::now();
    size_t accepted = 0;
    for (size_t length = 0; length <= original.size(); ++length) {
        std::vector<uint8_t> cut(original.begin(), original.begin() + std::ptrdiff_t(length));
        auto r = importBytes(cut, name);
        ASSERT_NO_FATAL_FAILURE(checkResult(r, name)) << "truncated to " << length;
        accepted += r.ok();
    }
    std::mt19937 rng(seed);
    constexpr int kFlips = 3000;
    for (int i = 0; i < kFlips; ++i) {
        std::vector<uint8_t> bytes = original;
        int changes = 1 + int(rng() % 4);
        for (int k = 0; k < changes; ++k) {
            size_t at = rng() % bytes.size();
            // Half bit flips, half arbitrary bytes (0xFF and 0x00 are common worst cases).
            if (rng() & 1)
                bytes[at] ^= uint8_t(1u << (rng() % 8));
            else
                bytes[at] = uint8_t(rng());
        }
        auto r = importBytes(bytes, name);
        ASSERT_NO_FATAL_FAILURE(checkResult(r, name)) << "mutation " << i;
        accepted += r.ok();
    }
    double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    ::testing::Test::RecordProperty("accepted", int(accepted));
    std::printf("%s: %zu truncations + %d mutations, %zu read as valid, %.2f s\n", name.c_str(),
                original.size() + 1, kFlips, accepted, seconds);
}

TEST(Mutation, TdddCube) {
    RS_READ_SHARED_OR_SKIP(bytes, "data/tddd/cube.iob");
    mutate(bytes, "cube.iob", 1);
}

TEST(Mutation, TdddTextured) {
    RS_READ_SHARED_OR_SKIP(bytes, "data/tddd/textured.iob");
    mutate(bytes, "textured.iob", 2);
}

TEST(Mutation, TdddHierarchyFromOurWriter) {
    TdddObject root;
    root.name = "ROOT";
    root.points = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    setTriangles(
        root,
        {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}});
    root.clst.assign(8, {1, 2, 3});
    root.edgeFlags = std::vector<uint8_t>(root.edges.size(), 0x80);
    TdddObject ball;
    ball.name = "BALL";
    ball.shape = 0;
    TdddObject ground;
    ground.name = "GROUND";
    ground.shape = 5;
    root.children = {ball, ground};
    mutate(writeTddd({root}), "ours.iob", 3);
}

TEST(Mutation, ThreeDs) {
    RS_READ_SHARED_OR_SKIP(bytes, "data/3ds/CameraRollAnimWithChildObject.3ds");
    mutate(bytes, "camera.3ds", 4);
}

TEST(Mutation, ThreeDsWithMaterials) {
    RS_READ_SHARED_OR_SKIP(bytes, "data/3ds/mp5_sil.3ds");
    mutate(bytes, "mp5_sil.3ds", 5);
}

TEST(Mutation, Nff) {
    RS_READ_SHARED_OR_SKIP(bytes, "data/nff/spd_small/tetra_s2.nff");
    mutate(bytes, "tetra_s2.nff", 6);
}

TEST(Mutation, NffCylindersAndPatches) {
    std::string text = "b 0.1 0.2 0.3\nv\nfrom 1 2 3\nat 0 0 0\nup 0 0 1\nangle 45\nhither 1\n"
                       "resolution 64 64\nl 1 2 3\nl 4 5 6 0.5 0.5 0.5\n"
                       "f 1 0 0 0.5 0.5 10 0 1\nc\n0 0 0 1\n0 0 2 0.5\ns 1 1 1 0.5\n"
                       "p 5\n0 0 0\n2 0 0\n2 2 0\n1 1 0\n0 2 0\n"
                       "pp 3\n0 0 0 0 0 1\n1 0 0 0 0 1\n0 1 0 0 0 1\n";
    mutate(std::vector<uint8_t>(text.begin(), text.end()), "small.nff", 7);
}

} // namespace
} // namespace rs::import::test
