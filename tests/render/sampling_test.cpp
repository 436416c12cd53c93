// Antialiasing, soft shadows and depth of field against geometry worked out here, and the
// determinism of every random number.
#include "render/renderer.h"
#include "test_support.h"

#include <cmath>
#include <glm/glm.hpp>
#include <gtest/gtest.h>
#include <vector>

namespace rs {
namespace {

Image renderWith(const std::string& script, render::RenderOptions options = {}) {
    std::string errors;
    auto file = test::compile(script, &errors);
    EXPECT_TRUE(file) << errors;
    if (!file) return {};
    return render::renderJob(file->root(), 0, options);
}

// A white wall left of an edge at wall x = `edgeX`, black right of it, 10 units in front of
// the camera; on a wall square to the view, screen and wall coordinates are related linearly.
std::string edgeScene(int samples, double edgeX) {
    char e[32];
    std::snprintf(e, sizeof e, "%.6f", edgeX);
    std::string x = e;
    return "SETSCREEN 40 40\nSETCAMERA <0,0,-10> <0,0,0> <0,1,0> 20 20\nPOINTLIGHT <0,0,-30>\n"
           "NEWSURFACE white BRIGHT\nDIFFUSE [255,255,255]\nSPECULAR [0,0,0]\n"
           "NEWSURFACE black BRIGHT\nDIFFUSE [0,0,0]\nSPECULAR [0,0,0]\n"
           "TRIANGLE white <-50,-50,0> <" +
           x + ",-50,0> <" + x +
           ",50,0>\n"
           "TRIANGLE white <-50,-50,0> <" +
           x +
           ",50,0> <-50,50,0>\n"
           "TRIANGLE black <" +
           x +
           ",-50,0> <50,-50,0> <50,50,0>\n"
           "TRIANGLE black <" +
           x + ",-50,0> <50,50,0> <" + x +
           ",50,0>\n"
           "ANTIALIAS " +
           std::to_string(samples) + "\nSTARTRENDER\n";
}

TEST(Antialias, EdgePixelsConvergeToTheFilteredCoverage) {
    const double step = 2 * 10 * std::tan(glm::radians(10.0)) / 40; // wall units per pixel
    const double width = 1.3;
    // The filter of docs/sampling.md integrated exactly: a gaussian (σ = 1 px) over a W×W box.
    auto coverage = [&](double x, double edge) {
        double lo = x - width / 2, hi = std::min(x + width / 2, edge);
        if (hi <= lo) return 0.0;
        auto cdf = [](double u) { return 0.5 * std::erf(u / std::sqrt(2.0)); };
        return (cdf(hi - x) - cdf(lo - x)) / (cdf(width / 2) - cdf(-width / 2));
    };
    // The edge swept across pixel 24 in ten steps; the RMS error over the sweep, per n.
    std::vector<double> rms;
    for (int n : {1, 2, 4, 8}) {
        double sum = 0;
        for (int k = 0; k < 10; ++k) {
            double edge = 24.05 + k * 0.1; // camera x of the edge
            Image img = renderWith(edgeScene(n, (edge - 20) * step));
            double expected = coverage(24, edge) * 255;
            sum += std::pow(img.pixel(24, 20)[0] - expected, 2.0);
        }
        rms.push_back(std::sqrt(sum / 10));
    }
    // A grid of n columns approximates the integral of a step to within a column's weight:
    // the error falls like 1/n.
    EXPECT_GT(rms[0], 40) << "one sample per pixel is 0 or 255";
    for (size_t i = 1; i < rms.size(); ++i) {
        EXPECT_LT(rms[i], rms[i - 1]) << "n = " << (1 << i);
        EXPECT_LE(rms[i], 0.6 * 255 / (1 << i)) << "n = " << (1 << i);
    }
    EXPECT_LE(rms.back(), 12.0);
}

// The rule of docs/sampling.md, applied here to the first pass (an ANTIALIAS 1 render, which is the
// same first pass): box edges, and every high-contrast cross with its four neighbours.
TEST(Antialias, SupersamplesExactlyThePixelsTheContrastTestPicks) {
    std::string scene =
        "SETSCREEN 48 36\nSETCAMERA <0,1,-8> <0,0.5,0> <0,1,0> 40 30\n"
        "SETWORLD [20,20,60] [10,10,10]\nPOINTLIGHT <-5,6,-5> SHADOW\n"
        "NEWSURFACE floor\nDIFFUSE [200,200,160]\nNEWSURFACE ball\nDIFFUSE [200,40,40]\n"
        "PLANE floor\nSPHERE ball <0,1,0> 1\nSPHERE ball <1.6,0.5,-1> 0.5\n";
    Image first = renderWith(scene + "STARTRENDER LEFT 2 TOP 3 RIGHT 44 BOTTOM 33\n");
    std::vector<uint8_t> map;
    render::RenderOptions options;
    options.sampleMap = &map;
    renderWith(scene +
                   "ANTIALIAS 3 CONTRAST [40,30,60]\nSTARTRENDER LEFT 2 TOP 3 RIGHT 44 BOTTOM 33\n",
               options);
    ASSERT_EQ(map.size(), size_t{48} * 36);
    const double threshold[3] = {40 / 255.0, 30 / 255.0, 60 / 255.0};
    std::vector<uint8_t> expected(map.size(), 0);
    auto mark = [&](int x, int y) {
        if (x >= 2 && x <= 44 && y >= 3 && y <= 33) expected[y * 48 + x] = 1;
    };
    for (int y = 3; y <= 33; ++y)
        for (int x = 2; x <= 44; ++x) {
            if (y == 3 || y == 33 || x == 2 || x == 44) {
                mark(x, y);
                continue;
            }
            bool high = false;
            for (int c = 0; c < 3; ++c) {
                int v[5] = {first.pixel(x, y)[c], first.pixel(x - 1, y)[c],
                            first.pixel(x + 1, y)[c], first.pixel(x, y - 1)[c],
                            first.pixel(x, y + 1)[c]};
                int lo = *std::min_element(v, v + 5), hi = *std::max_element(v, v + 5);
                if (hi + lo > 0 && double(hi - lo) / (hi + lo) > threshold[c]) high = true;
            }
            if (high) mark(x, y), mark(x - 1, y), mark(x + 1, y), mark(x, y - 1), mark(x, y + 1);
        }
    int count = 0;
    for (size_t i = 0; i < map.size(); ++i) {
        EXPECT_EQ(map[i], expected[i]) << "pixel " << i % 48 << "," << i / 48;
        count += map[i];
    }
    EXPECT_GT(count, 150);
    EXPECT_LT(count, 48 * 36 / 2) << "the test is adaptive, not everything";
}

TEST(SoftShadow, PenumbraOfASphereLightBehindADiskMatchesTheGeometry) {
    // A sphere light of radius R at height H above a floor, a horizontal opaque disk of radius r
    // at height h on the same axis. Seen from a floor point the light is a disk facing it; the
    // fraction of that disk not hidden by the blocker is integrated here on a fine grid, and
    // the render (8×8 jittered shadow rays) must follow it. Near the axis the shadow is complete
    // inside r − (R − r)·h/(H − h) and gone beyond r + (R + r)·h/(H − h).
    const double H = 10, R = 2, h = 5, r = 1.5;
    std::string disk;
    const int segments = 128;
    for (int k = 0; k < segments; ++k) {
        double a0 = 2 * M_PI * k / segments, a1 = 2 * M_PI * (k + 1) / segments;
        char buf[200];
        std::snprintf(buf, sizeof buf, "TRIANGLE blocker <0,%g,0> <%.6f,%g,%.6f> <%.6f,%g,%.6f>\n",
                      h, r * std::cos(a0), h, r * std::sin(a0), r * std::cos(a1), h,
                      r * std::sin(a1));
        disk += buf;
    }
    // The camera looks straight down from below the disk; the middle row sees the floor's x axis.
    const double fx = 2 * glm::degrees(std::atan(7.0 / 4.0));
    std::string lit =
        "SETSCREEN 141 5\nSETCAMERA <0,4,0> <0,0,0> <0,0,1> " + std::to_string(fx) +
        " 3\nSETWORLD [0,0,0] RANDJIT\nPOINTLIGHT <0,10,0> [255,255,255] SIZE 2 SHADOW\n"
        "DISTRIB SOFTSHADOW 8\nNEWSURFACE floor\nDIFFUSE [255,255,255]\nSPECULAR [0,0,0]\n"
        "NEWSURFACE blocker\nPLANE floor\n";
    Image img = renderWith(lit + disk + "STARTRENDER\n");
    Image open = renderWith(lit + "STARTRENDER\n");
    auto visible = [&](double px) {
        glm::dvec3 p(px, 0, 0), c(0, H, 0);
        glm::dvec3 t = glm::normalize(p - c);
        glm::dvec3 u = glm::normalize(glm::cross(t, glm::dvec3(0, 0, 1))), v = glm::cross(t, u);
        int seen = 0, total = 0;
        const int grid = 160;
        for (int i = 0; i < grid; ++i)
            for (int j = 0; j < grid; ++j) {
                double a = 2 * (i + 0.5) / grid - 1, b = 2 * (j + 0.5) / grid - 1;
                if (a * a + b * b > 1) continue;
                glm::dvec3 q = c + R * (a * u + b * v);
                double s = (h - p.y) / (q.y - p.y); // where the segment crosses the disk's height
                glm::dvec3 x = p + s * (q - p);
                ++total;
                seen += x.x * x.x + x.z * x.z > r * r;
            }
        return double(seen) / total;
    };
    const double halfWidth = 7.0;
    double worst = 0, lastDark = -1, firstLit = 1e9;
    for (uint32_t x = 70; x < 141; ++x) {
        double fxw = (double(x) - 70.5) / 70.5 * halfWidth;
        double seen = double(img.pixel(x, 2)[0]) / std::max<int>(open.pixel(x, 2)[0], 1);
        double expected = visible(fxw);
        worst = std::max(worst, std::abs(seen - expected));
        if (expected <= 0.0) lastDark = fxw;
        if (expected >= 1.0 && firstLit > 1e8) firstLit = fxw;
    }
    EXPECT_LE(worst, 0.06) << "the rendered penumbra follows the integrated one";
    const double pixel = halfWidth / 70.5;
    EXPECT_NEAR(lastDark, r - (R - r) * h / (H - h), 2 * pixel)
        << "the integration agrees with the formula";
    // Off the axis the light's disk tilts to face the floor point, which only widens the penumbra.
    EXPECT_GE(firstLit, r + (R + r) * h / (H - h) - pixel);
    EXPECT_LE(firstLit, r + (R + r) * h / (H - h) + 0.7);
    // A point light (no SIZE) has a hard edge at r·H/(H − h).
    std::string hard = lit;
    hard.replace(hard.find("SIZE 2 "), 7, "");
    Image sharp = renderWith(hard + disk + "STARTRENDER\n");
    int partial = 0;
    for (uint32_t x = 70; x < 141; ++x) {
        double seen = double(sharp.pixel(x, 2)[0]) / std::max<int>(open.pixel(x, 2)[0], 1);
        partial += seen > 0.01 && seen < 0.99;
    }
    EXPECT_LE(partial, 1);
}

// A white/black edge on a wall at distance D, camera focused at F, square lens of half-size A: each
// wall point blurs over A·|1 − D/F| world units either side (docs/sampling.md, "Depth of field"),
// so the edge becomes a ramp of that half-width.
double rampHalfWidthPixels(double wallDistance, double aperture) {
    char buf[900];
    std::snprintf(
        buf, sizeof buf,
        "SETSCREEN 100 5\nSETCAMERA <0,0,0> <0,0,10> <0,1,0> 30 1.5 10 %g\nSETWORLD [0,0,0] "
        "RANDJIT\n"
        "POINTLIGHT <0,0,-5>\nNEWSURFACE white BRIGHT\nDIFFUSE [255,255,255]\nSPECULAR [0,0,0]\n"
        "NEWSURFACE black BRIGHT\nDIFFUSE [0,0,0]\nSPECULAR [0,0,0]\n"
        "TRIANGLE white <-50,-50,%g> <0,-50,%g> <0,50,%g>\nTRIANGLE white <-50,-50,%g> <0,50,%g> "
        "<-50,50,%g>\n"
        "TRIANGLE black <0,-50,%g> <50,-50,%g> <50,50,%g>\nTRIANGLE black <0,-50,%g> <50,50,%g> "
        "<0,50,%g>\n"
        "ANTIALIAS 8\nSTARTRENDER\n",
        aperture, wallDistance, wallDistance, wallDistance, wallDistance, wallDistance,
        wallDistance, wallDistance, wallDistance, wallDistance, wallDistance, wallDistance,
        wallDistance);
    Image img = renderWith(buf);
    // The ramp's extent: from the last column above 95 % to the first below 5 %.
    int first = -1, last = -1;
    for (int x = 0; x < 100; ++x) {
        int v = img.pixel(x, 2)[0];
        if (v >= 242) first = x;
        if (v <= 13 && last < 0) last = x;
    }
    return (last - first) / 2.0;
}

TEST(DepthOfField, BlurGrowsWithDistanceFromTheFocalSphere) {
    const double F = 10, A = 1.0;
    auto expectedPixels = [&](double D) {
        double worldHalf = A * std::abs(1 - D / F);
        double pixelsPerUnit = 100 / (2 * D * std::tan(glm::radians(15.0)));
        return worldHalf * pixelsPerUnit;
    };
    double atFocus = rampHalfWidthPixels(10, A);
    EXPECT_LE(atFocus, 1.5) << "in focus the edge is as sharp as the pixel filter makes it";
    for (double D : {14.0, 20.0}) {
        double measured = rampHalfWidthPixels(D, A);
        EXPECT_NEAR(measured, expectedPixels(D), 1.5) << "wall at " << D;
        EXPECT_GT(measured, atFocus + 1.5);
    }
}

TEST(DepthOfField, APointAtTheFocalDistanceRendersAsWithThePinhole) {
    std::string scene = "SETSCREEN 40 30\nSETWORLD [0,0,0] RANDJIT\nPOINTLIGHT <0,0,-20>\n"
                        "NEWSURFACE s BRIGHT\nDIFFUSE [255,200,0]\nSPECULAR [0,0,0]\n"
                        "TRIANGLE s <-1,-1,0> <1,-0.5,0> <0,1.2,0>\nANTIALIAS 4\n";
    // A lens too small to blur, so every pixel is supersampled the same way.
    Image pinhole = renderWith("SETCAMERA <0,0,-10> <0,0,0> <0,1,0> 20 15 10 0.00001\n" + scene +
                               "STARTRENDER\n");
    Image lens =
        renderWith("SETCAMERA <0,0,-10> <0,0,0> <0,1,0> 20 15 10 0.4\n" + scene + "STARTRENDER\n");
    Image blurred =
        renderWith("SETCAMERA <0,0,-10> <0,0,0> <0,1,0> 20 15 6 0.4\n" + scene + "STARTRENDER\n");
    int worstFocused = 0, worstBlurred = 0;
    double meanFocused = 0;
    for (size_t i = 0; i < pinhole.pixels.size(); ++i) {
        worstFocused = std::max(worstFocused, std::abs(pinhole.pixels[i] - lens.pixels[i]));
        worstBlurred = std::max(worstBlurred, std::abs(pinhole.pixels[i] - blurred.pixels[i]));
        meanFocused += std::abs(pinhole.pixels[i] - lens.pixels[i]);
    }
    meanFocused /= pinhole.pixels.size();
    // The triangle lies in a plane, not on the focal sphere, so off the axis it is a hair out of
    // focus: at an edge one of a pixel's 16 sub-rays may cross over (at most 1/16 of its value).
    EXPECT_LE(worstFocused, 20);
    EXPECT_LE(meanFocused, 0.5);
    EXPECT_GT(worstBlurred, 60) << "out of focus it must differ";
}

TEST(Sampling, SamePixelsForAnyThreadCountWithAndWithoutJitter) {
    for (const char* jitter : {"", " RANDJIT"}) {
        std::string scene =
            std::string("SETSCREEN 64 48\nSETCAMERA <0,2,-8> <0,0.5,0> <0,1,0> 40 30 8 0.3\n"
                        "SETWORLD [20,20,60] [10,10,10]") +
            jitter +
            "\nPOINTLIGHT <-5,6,-5> SIZE 1 SHADOW\nDISTRIB SOFTSHADOW 3\nANTIALIAS 3\n"
            "NEWSURFACE floor\nDIFFUSE [200,200,160]\nNEWSURFACE ball\nDIFFUSE [200,40,40]\n"
            "REFLECT [100,100,100]\nPLANE floor\nSPHERE ball <0,1,0> 1\nSTARTRENDER\n";
        render::RenderOptions one, many;
        one.threads = 1;
        many.threads = 3;
        Image a = renderWith(scene, one), b = renderWith(scene, many), c = renderWith(scene);
        EXPECT_EQ(a.pixels, b.pixels) << jitter;
        EXPECT_EQ(a.pixels, c.pixels) << jitter;
        render::RenderOptions other;
        other.seed = 7;
        Image d = renderWith(scene, other);
        if (*jitter) {
            EXPECT_NE(a.pixels, d.pixels) << "RANDJIT samples follow the seed";
        } else {
            EXPECT_EQ(a.pixels, d.pixels) << "without RANDJIT nothing is random";
        }
    }
}

TEST(Sampling, ReferenceConvergesAndJobSettingsApproachIt) {
    std::string scene =
        "SETSCREEN 48 36\nSETCAMERA <0,2,-8> <0,0.5,0> <0,1,0> 40 30\nSETWORLD [20,20,60] "
        "[10,10,10] RANDJIT\n"
        "POINTLIGHT <-5,6,-5> SIZE 1.5 SHADOW\nNEWSURFACE floor\nDIFFUSE [200,200,160]\n"
        "NEWSURFACE ball\nDIFFUSE [200,40,40]\nPLANE floor\nSPHERE ball <0,1,0> 1\nSTARTRENDER\n";
    render::RenderOptions ref;
    ref.referenceSide = 16;
    Image reference = renderWith(scene, ref);
    auto rmse = [&](const Image& img) {
        double s = 0;
        for (size_t i = 0; i < img.pixels.size(); ++i)
            s += std::pow(img.pixels[i] - reference.pixels[i], 2.0);
        return std::sqrt(s / img.pixels.size());
    };
    render::RenderOptions coarse, fine;
    coarse.antialias = 2, coarse.softShadow = 2;
    fine.antialias = 6, fine.softShadow = 6;
    double eCoarse = rmse(renderWith(scene, coarse)), eFine = rmse(renderWith(scene, fine));
    EXPECT_LT(eFine, eCoarse);
    EXPECT_LT(eFine, 4.0);
}

} // namespace
} // namespace rs
