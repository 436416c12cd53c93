#include "sceneio/dump.h"
#include "sceneio/scene_file.h"
#include "test_support.h"

#include <gtest/gtest.h>
#include <sstream>

namespace rs {
namespace {

const char* kScript = R"(
SETSCREEN 16 12
SETCAMERA <0,2,-8> <0,0,0> <0,1,0> 40 30
SETWORLD [10,20,30] [5,5,5] FOGLEN=40 FOGHEIGHT=1
POINTLIGHT <-5,8,-5> SHADOW
SPOTLIGHT <5,8,-5> [200,100,50] LOOKPOINT <0,0,0> ANGLE 30 FALLOFFRADIUS 0.5
NEWSURFACE floor
DIFFUSE [200,200,200]
NEWSURFACE glass
TRANSPAR [200,230,255]
REFRINDEX 1.4
REFLECT [30,30,30]
PLANE floor
SPHERE glass <0,1,0> 1
SPHERE floor <1.5,0.5,1> 0.5
SPHERE floor <-1.5,0.5,1> 0.5
TRIANGLE floor <-1,0,2> <1,0,2> <0,1.5,2>
TRIANGLE glass <-1,0,3> <1,0,3> <0,1.5,3> <0,0,-1> <0,0,-1> <0,0.2,-1>
NEWACTOR hop <0,0,0>
POSITION 0 1 <0,1,0> SPLINE
ALIGNMENT 0 1 <0,45,0>
SPHERE floor <0,2,1> 0.3 ACTOR hop
PLANE floor <0,-1,0> <0,1,0> ACTOR hop
STARTRENDER FROM 0 TO 1
SAVEPIC small.png
)";

std::vector<uint8_t> compiledBytes() {
    auto file = test::compile(kScript);
    EXPECT_TRUE(file);
    if (!file) return {};
    auto b = file->bytes();
    return {b.begin(), b.end()};
}

std::string dumpText(std::span<const uint8_t> bytes,
                     sceneio::DumpFormat f = sceneio::DumpFormat::Text) {
    std::ostringstream out;
    sceneio::dump(bytes, f, out);
    return out.str();
}

TEST(SceneFile, DumpShowsEveryFieldStably) {
    std::vector<uint8_t> bytes = compiledBytes();
    ASSERT_FALSE(bytes.empty());
    std::string text = dumpText(bytes);
    for (const std::string& expected : std::initializer_list<std::string>{
             "format_version: " + std::to_string(sceneio::kFormatVersion),
             "source: \"test.ray\"",
             "scenes: 1",
             "surfaces: 2",
             "name: \"floor\"",
             "diffuse: {x: 0.784313738, y: 0.784313738, z: 0.784313738}",
             "refrindex: 1.39999998",
             "kind: \"Spot\"",
             "cos_angle: 0.866025388",
             "spheres: 3",
             "[0]: {center: {x: 0, y: 1, z: 0}, radius: 1, surface: 1}",
             "triangles: 2",
             "surface_flags: 2147483649",
             "octree_depth: 3",
             "built: true",
             "jobs: 1",
             "width: 16",
             "fog_length: 40",
             "name: \"small.png\"",
             "format: \"Png\"",
             "actors: 1",
             "name: \"hop\"",
             "spline: true",
             "plane_actors: 2"})
        EXPECT_NE(text.find(expected), std::string::npos) << "missing: " << expected << "\n"
                                                          << text;
    EXPECT_EQ(text, dumpText(compiledBytes())) << "the same script dumps to the same text";
}

TEST(SceneFile, JsonDumpIsValidLookingJson) {
    std::string json = dumpText(compiledBytes(), sceneio::DumpFormat::Json);
    ASSERT_FALSE(json.empty());
    EXPECT_EQ(json.front(), '{');
    EXPECT_NE(json.find("\"format_version\": " + std::to_string(sceneio::kFormatVersion)),
              std::string::npos);
    EXPECT_NE(json.find("\"spheres\": ["), std::string::npos);
    EXPECT_NE(json.find("\"kind\": \"Spot\""), std::string::npos);
    int depth = 0;
    bool inString = false;
    for (size_t i = 0; i < json.size(); ++i) {
        char c = json[i];
        if (c == '"' && (i == 0 || json[i - 1] != '\\')) inString = !inString;
        if (inString) continue;
        depth += (c == '{' || c == '[') - (c == '}' || c == ']');
        ASSERT_GE(depth, 0);
        if (c == ',') {
            EXPECT_NE(json[i + 1], '}') << "no trailing commas";
        }
    }
    EXPECT_EQ(depth, 0);
}

TEST(SceneFile, ForeignAndTruncatedFilesAreRefused) {
    auto empty = sceneio::SceneFile::fromBuffer({}, "empty.rsb");
    ASSERT_FALSE(empty);
    EXPECT_NE(empty.error().message.find("not a scene file"), std::string::npos);
    std::vector<uint8_t> png = {0x89, 'P', 'N', 'G', 0x0D, 0x0A, 0x1A, 0x0A, 0, 0, 0, 13};
    auto foreign = sceneio::SceneFile::fromBuffer(png, "x.png");
    ASSERT_FALSE(foreign);
    EXPECT_NE(foreign.error().message.find("RSB1"), std::string::npos);
    auto missing = sceneio::SceneFile::open("/nonexistent/scene.rsb");
    ASSERT_FALSE(missing);
    EXPECT_NE(missing.error().message.find("cannot open"), std::string::npos);
}

// Every truncation and a byte flip at every offset: each either fails with a message or
// loads and renders without reading out of bounds (this test runs under ASan and UBSan too).
TEST(SceneFile, EveryTruncationAndByteFlipIsACleanErrorOrRenders) {
    std::vector<uint8_t> bytes = compiledBytes();
    ASSERT_GT(bytes.size(), 500u);
    size_t refused = 0, rendered = 0;
    auto tryLoad = [&](std::vector<uint8_t> data) {
        auto file = sceneio::SceneFile::fromBuffer(std::move(data), "mutant.rsb");
        if (!file) {
            EXPECT_FALSE(file.error().message.empty());
            ++refused;
            return;
        }
        for (uint32_t j = 0; j < (file->root().jobs() ? file->root().jobs()->size() : 0); ++j) {
            const fb::Job& job = *file->root().jobs()->Get(j);
            // A flip can legitimately ask for a big picture; render those only in part.
            if (uint64_t(job.width()) * job.height() > 64 * 64) continue;
            Image img = test::render(*file, j, 1);
            EXPECT_EQ(img.width, job.width());
        }
        ++rendered;
    };
    for (size_t n = 0; n < bytes.size(); ++n) tryLoad({bytes.begin(), bytes.begin() + n});
    for (size_t i = 0; i < bytes.size(); ++i) {
        std::vector<uint8_t> flipped = bytes;
        flipped[i] ^= 0xFF;
        tryLoad(std::move(flipped));
    }
    EXPECT_GE(refused, bytes.size()) << "every truncation must be refused";
    EXPECT_GT(rendered, 0u) << "flips of pixel values still give valid scenes";
}

} // namespace
} // namespace rs
