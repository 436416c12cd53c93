// Textures, brushes, the backdrop and the reflection map as rendered, against the formulas of
// docs/textures.md and docs/shading.md, and the original renderer's own pictures of scripts that
// use them.
#include "base/files.h"
#include "image/compare.h"
#include "prerequisites.h"
#include "spec_camera.h"
#include "test_support.h"

#include <cmath>
#include <filesystem>
#include <glm/glm.hpp>
#include <gtest/gtest.h>

namespace rs {
namespace {

namespace fs = std::filesystem;
using glm::dvec3;

using test::SpecCamera;

int channelError(const Image& img, uint32_t x, uint32_t y, const uint8_t* expected) {
    const uint8_t* p = img.pixel(x, y);
    return std::max(
        {std::abs(p[0] - expected[0]), std::abs(p[1] - expected[1]), std::abs(p[2] - expected[2])});
}

class PictureDir : public ::testing::Test {
  protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() /
               ("rs_texr_" + std::to_string(getpid()) + "_" +
                ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::remove_all(dir_);
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }
    // A picture whose every pixel differs from its neighbours, written as PNG.
    std::string picture(const std::string& name, uint32_t w, uint32_t h, Image* out = nullptr) {
        Image img = Image::blank(w, h);
        for (uint32_t y = 0; y < h; ++y)
            for (uint32_t x = 0; x < w; ++x) {
                uint8_t* p = img.pixel(x, y);
                p[0] = static_cast<uint8_t>(40 + x * 200 / w);
                p[1] = static_cast<uint8_t>(40 + y * 200 / h);
                p[2] = static_cast<uint8_t>(((x + y) % 2) * 200 + 20);
            }
        std::string path = (dir_ / name).string();
        EXPECT_TRUE(writeImage(path, img, ImageFormat::Png));
        if (out) *out = img;
        return path;
    }
    fs::path dir_;
};

TEST(TextureRender, CheckerFollowsTheCellParity) {
    Image img = test::renderScript(R"(
SETSCREEN 80 60
SETCAMERA <0,6,-3> <0,0,1> <0,1,0> 60 47
POINTLIGHT <0,50,0>
NEWSURFACE floor BRIGHT
DIFFUSE [255,0,0]
SPECULAR [0,0,0]
IMTEXTURE checker.itx <0,0.5,0> <0,0,0> <1,1,1> 0 0 255
PLANE floor
STARTRENDER
)");
    SpecCamera cam({0, 6, -3}, {0, 0, 1}, {0, 1, 0}, 60, 47, 80, 60);
    const uint8_t red[3] = {255, 0, 0}, blue[3] = {0, 0, 255};
    int odd = 0, even = 0;
    for (uint32_t y = 0; y < 60; ++y)
        for (uint32_t x = 0; x < 80; ++x) {
            dvec3 d = cam.direction(x, y);
            if (d.y >= -1e-3) continue;
            dvec3 p = cam.eye + (-cam.eye.y / d.y) * d;
            // Texture space relative to POS <0,0.5,0>, cells of size 1.
            dvec3 h = p - dvec3(0, 0.5, 0);
            auto nearEdge = [](double v) { return std::abs(v - std::round(v)) < 0.02; };
            if (nearEdge(h.x) || nearEdge(h.z)) continue;
            long parity = static_cast<long>(std::floor(h.x) + std::floor(h.y) + std::floor(h.z));
            bool isOdd = (parity % 2 + 2) % 2 == 1;
            (isOdd ? odd : even)++;
            EXPECT_LE(channelError(img, x, y, isOdd ? blue : red), 1)
                << "pixel " << x << "," << y << " " << test::pixelText(img, x, y);
        }
    EXPECT_GT(odd, 500);
    EXPECT_GT(even, 500);
}

TEST_F(PictureDir, FlatBrushMapsThePictureOntoItsRectangle) {
    Image pic;
    std::string path = picture("pic.png", 8, 6, &pic);
    Image img = test::renderScript(R"(
SETSCREEN 100 80
SETCAMERA <0,0,-10> <0,0,0> <0,1,0> 30 24
POINTLIGHT <0,0,-50>
NEWSURFACE wall BRIGHT
DIFFUSE [10,10,10]
SPECULAR [0,0,0]
BRUSH ")" + path + R"(" COLOR FLAT <0.3,-0.2,0> <0,0,0> <2,1.5,1>
PLANE wall <0,0,0> <0,0,-1>
STARTRENDER
)");
    SpecCamera cam({0, 0, -10}, {0, 0, 0}, {0, 1, 0}, 30, 24, 100, 80);
    const uint8_t grey[3] = {10, 10, 10};
    int inside = 0;
    for (uint32_t y = 0; y < 80; ++y)
        for (uint32_t x = 0; x < 100; ++x) {
            dvec3 d = cam.direction(x, y);
            dvec3 q = cam.eye + (10 / d.z) * d - dvec3(0.3, -0.2, 0);
            // FLAT without REPEAT (docs/textures.md, "Brush coordinates"):
            // U = (q.x + s.x)/(2 s.x), V = 1 − (q.y + s.y)/(2 s.y).
            double u = (q.x + 2) / 4, v = 1 - (q.y + 1.5) / 3;
            double fu = u * pic.width, fv = v * pic.height;
            if (std::abs(fu - std::round(fu)) < 0.05 || std::abs(fv - std::round(fv)) < 0.05)
                continue;
            if (std::abs(q.x) > 2 || std::abs(q.y) > 1.5) {
                EXPECT_LE(channelError(img, x, y, grey), 1)
                    << "outside the brush at " << x << "," << y;
                continue;
            }
            ++inside;
            const uint8_t* expected =
                pic.pixel(static_cast<uint32_t>(fu), static_cast<uint32_t>(fv));
            EXPECT_LE(channelError(img, x, y, expected), 1)
                << "pixel " << x << "," << y << " is " << test::pixelText(img, x, y)
                << ", the brush has "
                << test::pixelText(pic, static_cast<uint32_t>(fu), static_cast<uint32_t>(fv));
        }
    EXPECT_GT(inside, 2000);
}

TEST_F(PictureDir, BackdropShowsUndistortedThroughATransparentSphere) {
    Image pic;
    std::string path = picture("back.png", 50, 20, &pic);
    std::string scene = R"(
SETSCREEN 100 80
SETWORLD [0,0,0] BACKDROP ")" +
                        path + R"("
POINTLIGHT <0,0,-50>
NEWSURFACE glass
DIFFUSE [0,0,0]
SPECULAR [0,0,0]
REFRINDEX 1.5
TRANSPAR )";
    Image clear =
        test::renderScript(scene + "[255,255,255]\nSPHERE glass <0,0,0> 3\nSTARTRENDER\n");
    Image tinted =
        test::renderScript(scene + "[255,128,255]\nSPHERE glass <0,0,0> 3\nSTARTRENDER\n");
    int covered = 0;
    SpecCamera cam({0, 0, -10}, {0, 0, 0}, {0, 1, 0}, 45, 45, 100, 80);
    for (uint32_t y = 0; y < 80; ++y)
        for (uint32_t x = 0; x < 100; ++x) {
            // The backdrop is scaled nearest-neighbour to the picture size (docs/shading.md,
            // "Backdrop").
            const uint8_t* b = pic.pixel(x * 50 / 100, y * 20 / 80);
            EXPECT_LE(channelError(clear, x, y, b), 1)
                << "a clear sphere shows the backdrop as it is";
            dvec3 d = cam.direction(x, y);
            dvec3 f = cam.eye;
            double t = -glm::dot(f, d);
            double dist = glm::length(f + t * d);
            if (std::abs(dist - 3) < 0.05) continue;
            // Through the sphere the light crosses two surfaces, each filtering by TRANSPAR.
            uint8_t expected[3] = {b[0], static_cast<uint8_t>(b[1] * (128 / 255.0) * (128 / 255.0)),
                                   b[2]};
            if (dist < 3) ++covered;
            EXPECT_LE(channelError(tinted, x, y, dist < 3 ? expected : b), 1) << x << "," << y;
        }
    EXPECT_GT(covered, 1000);
}

TEST_F(PictureDir, MirrorSphereSeesTheReflectionMap) {
    // A smooth map, so bilinear interpolation makes no difference the tolerance cannot hold.
    Image map = Image::blank(64, 32);
    for (uint32_t y = 0; y < 32; ++y)
        for (uint32_t x = 0; x < 64; ++x) {
            uint8_t* p = map.pixel(x, y);
            p[0] = static_cast<uint8_t>(128 + 100 * std::sin(2 * M_PI * (x + 0.5) / 64));
            p[1] = static_cast<uint8_t>(20 + y * 7);
            p[2] = 90;
        }
    std::string path = (dir_ / "map.png").string();
    ASSERT_TRUE(writeImage(path, map, ImageFormat::Png));
    Image img = test::renderScript(R"(
SETSCREEN 80 80
SETWORLD [0,0,0] REFLMAP ")" + path +
                                   R"("
NEWSURFACE mirror
DIFFUSE [0,0,0]
SPECULAR [0,0,0]
REFLECT [255,255,255]
SPHERE mirror <0,0,0> 3.5
STARTRENDER
)");
    SpecCamera cam({0, 0, -10}, {0, 0, 0}, {0, 1, 0}, 45, 45, 80, 80);
    auto sample = [&](dvec3 d) {
        double v = std::acos(std::clamp(d.y, -1.0, 1.0)) / M_PI, u = 0;
        if (std::sin(M_PI * v) > 1e-9) {
            double t = std::acos(std::clamp(d.x / std::sin(M_PI * v), -1.0, 1.0)) / (2 * M_PI);
            u = d.z > 0 ? 1 - t : t;
        }
        double x = u * 64, y = v * 32, fx = x - std::floor(x), fy = y - std::floor(y);
        auto at = [&](long i, long j, int c) {
            return double(map.pixel(((i % 64) + 64) % 64, ((j % 32) + 32) % 32)[c]);
        };
        dvec3 out;
        long i = static_cast<long>(std::floor(x)), j = static_cast<long>(std::floor(y));
        for (int c = 0; c < 3; ++c)
            out[c] = (at(i, j, c) * (1 - fx) + at(i + 1, j, c) * fx) * (1 - fy) +
                     (at(i, j + 1, c) * (1 - fx) + at(i + 1, j + 1, c) * fx) * fy;
        return out;
    };
    int checked = 0;
    for (uint32_t y = 0; y < 80; ++y)
        for (uint32_t x = 0; x < 80; ++x) {
            dvec3 d = cam.direction(x, y);
            double b = glm::dot(cam.eye, d);
            double disc = 3.5 * 3.5 - glm::dot(cam.eye - b * d, cam.eye - b * d);
            if (disc < 0.2) continue;
            dvec3 p = cam.eye + (-b - std::sqrt(disc)) * d;
            dvec3 n = glm::normalize(p);
            dvec3 r = d - 2 * glm::dot(d, n) * n;
            if (std::abs(r.y) > 0.97) continue; // near the poles the lookup turns fast
            dvec3 e = sample(r);
            uint8_t expected[3] = {uint8_t(e.r), uint8_t(e.g), uint8_t(e.b)};
            ++checked;
            EXPECT_LE(channelError(img, x, y, expected), 2)
                << x << "," << y << " " << test::pixelText(img, x, y);
        }
    EXPECT_GT(checked, 1500);
}

// The original RayStorm's renders of its own scripts, from the command streams they send.
// Noise-free scenes match but for a few rim pixels (the original's self-intersection
// artefacts and single-precision spheres); marble has our own noise tables, so only its
// overall colour is compared.
struct OriginalCase {
    const char* name;
    double maxOffFraction; // pixels off by more than 1
    double maxRmse;
};

class Original : public ::testing::TestWithParam<OriginalCase> {};

TEST_P(Original, MatchesTheOriginalRender) {
    std::string shared = test::sharedDir();
    if (shared.empty())
        RS_SKIP_MISSING("the shared reference directory " << RS_SHARED_DIR << " is absent");
    const OriginalCase& c = GetParam();
    std::string dir = shared + "/scenes/original/renders/";
    for (bool hires : {false, true}) {
        auto cmds = readFile(dir + c.name + ".cmds");
        ASSERT_TRUE(cmds);
        std::string script = *cmds;
        if (hires) {
            size_t at = script.find("SETSCREEN 160 128");
            if (at != std::string::npos)
                script.replace(at, 17, "SETSCREEN 640 512");
            else
                script = "SETSCREEN 512 512\n" + script;
        }
        // The stream is compiled as if it were a file beside the renders, so /brushes resolves.
        std::string path = dir + c.name + ".cmds";
        std::string errors;
        auto file = test::compile(script, &errors, path);
        ASSERT_TRUE(file) << errors;
        Image ours = test::render(*file);
        auto original = readImage(dir + c.name + (hires ? "_hires.png" : ".png"));
        ASSERT_TRUE(original);
        auto diff = compareImages(ours, *original);
        ASSERT_TRUE(diff) << diff.error().message;
        uint64_t off = 0;
        for (size_t i = 0; i < ours.pixels.size(); i += 3)
            for (int k = 0; k < 3; ++k)
                if (std::abs(ours.pixels[i + k] - original->pixels[i + k]) > 1) {
                    ++off;
                    break;
                }
        EXPECT_LE(double(off) / diff->pixelCount, c.maxOffFraction)
            << c.name << (hires ? " hires: " : ": ") << describe(*diff);
        EXPECT_LE(diff->rmse, c.maxRmse)
            << c.name << (hires ? " hires: " : ": ") << describe(*diff);
    }
}

INSTANTIATE_TEST_SUITE_P(Scripts, Original,
                         ::testing::Values(OriginalCase{"fog1", 0.0005, 0.5},
                                           OriginalCase{"simple", 0.0005, 0.6},
                                           OriginalCase{"brush", 0.0005, 0.5},
                                           OriginalCase{"attrtest", 0.02, 3.0}),
                         [](const auto& test) { return std::string(test.param.name); });

TEST(OriginalMarble, SameBackgroundAndColoursWithOurOwnNoise) {
    std::string shared = test::sharedDir();
    if (shared.empty())
        RS_SKIP_MISSING("the shared reference directory " << RS_SHARED_DIR << " is absent");
    std::string dir = shared + "/scenes/original/renders/";
    auto cmds = readFile(dir + "marble.cmds");
    ASSERT_TRUE(cmds);
    auto file = test::compile(*cmds, nullptr, dir + "marble.cmds");
    ASSERT_TRUE(file);
    Image ours = test::render(*file);
    auto original = readImage(dir + "marble.png");
    ASSERT_TRUE(original);
    // Mean colour of each sphere's half of the picture, and the background pixels exactly.
    for (uint32_t half = 0; half < 2; ++half) {
        double a[3] = {0, 0, 0}, b[3] = {0, 0, 0};
        size_t n = 0;
        for (uint32_t y = 0; y < ours.height; ++y)
            for (uint32_t x = half * 80; x < half * 80 + 80; ++x) {
                const uint8_t *p = ours.pixel(x, y), *q = original->pixel(x, y);
                bool background = q[0] == 255 && q[1] == 0 && q[2] == 255;
                if (background) {
                    EXPECT_EQ(p[0], 255);
                    EXPECT_EQ(p[1], 0);
                    continue;
                }
                for (int c = 0; c < 3; ++c) a[c] += p[c], b[c] += q[c];
                ++n;
            }
        ASSERT_GT(n, 2000u);
        for (int c = 0; c < 3; ++c)
            EXPECT_NEAR(a[c] / n, b[c] / n, 8.0) << "half " << half << " channel " << c;
    }
}

} // namespace
} // namespace rs
