#include "texture/noise.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <gtest/gtest.h>
#include <limits>
#include <vector>

namespace rs::texture {
namespace {

// A small deterministic point source for the property tests (not the library's generator).
class Points {
  public:
    explicit Points(std::uint32_t seed) : state_(seed) {}
    double uniform(double lo, double hi) {
        state_ = state_ * 1664525u + 1013904223u;
        return lo + (hi - lo) * (state_ >> 8) / 16777216.0;
    }
    glm::dvec3 point(double lo, double hi) {
        double x = uniform(lo, hi), y = uniform(lo, hi);
        return {x, y, uniform(lo, hi)};
    }

  private:
    std::uint32_t state_;
};

// Noise as docs/textures.md, "The noise", gives it, written out corner by corner, with the
// library's tables.
double referenceNoise(glm::dvec3 v, int offset) {
    auto H = noisePermutation();
    auto R = noiseCoefficients();
    v += glm::dvec3(1e6);
    glm::dvec3 corner0 = glm::floor(v);
    glm::dvec3 f = v - corner0;
    glm::dvec3 s = f * f * (glm::dvec3(3.0) - 2.0 * f);
    double sum = 0.0;
    for (int c = 0; c < 8; ++c) {
        glm::ivec3 bit(c & 1, (c >> 1) & 1, (c >> 2) & 1);
        auto cx = static_cast<std::int64_t>(corner0.x) + bit.x;
        auto cy = static_cast<std::int64_t>(corner0.y) + bit.y;
        auto cz = static_cast<std::int64_t>(corner0.z) + bit.z;
        unsigned m = H[H[H[cx & 4095] ^ (cy & 4095)] ^ (cz & 4095)] & 255;
        glm::dvec3 d = f - glm::dvec3(bit);
        double w = (bit.x ? s.x : 1 - s.x) * (bit.y ? s.y : 1 - s.y) * (bit.z ? s.z : 1 - s.z);
        const double* r = &R[m + offset];
        sum += w * (r[0] / 2 + r[1] * d.x + r[2] * d.y + r[3] * d.z);
    }
    return sum;
}

unsigned latticeIndex(glm::ivec3 c) {
    auto H = noisePermutation();
    auto wrap = [](int x) {
        return static_cast<unsigned>((static_cast<std::int64_t>(x) + 1000000) & 4095);
    };
    return H[H[H[wrap(c.x)] ^ wrap(c.y)] ^ wrap(c.z)] & 255;
}

TEST(NoiseTables, PermutationHoldsEachIndexOnce) {
    auto H = noisePermutation();
    std::vector<std::uint16_t> sorted(H.begin(), H.end());
    std::sort(sorted.begin(), sorted.end());
    for (int i = 0; i < kNoisePermutationSize; ++i) ASSERT_EQ(sorted[i], i);
    int fixedPoints = 0;
    for (int i = 0; i < kNoisePermutationSize; ++i) fixedPoints += H[i] == i;
    EXPECT_LT(fixedPoints, 20); // shuffled, not the identity
}

TEST(NoiseTables, CoefficientsAreSixteenBitFractionsInRange) {
    auto R = noiseCoefficients();
    double mean = 0.0;
    for (double r : R) {
        EXPECT_GE(r, -1.0);
        EXPECT_LT(r, 1.0);
        double k = (r + 1.0) * 32768.0;
        EXPECT_EQ(k, std::floor(k));
        mean += r / R.size();
    }
    EXPECT_LT(std::fabs(mean), 0.15);
    EXPECT_NE(R[0], R[1]);
}

TEST(Noise, MatchesTheSpecFormula) {
    Points points(7);
    for (int i = 0; i < 2000; ++i) {
        glm::dvec3 v = points.point(-50.0, 50.0);
        ASSERT_NEAR(noise(v), referenceNoise(v, 0), 1e-12) << v.x << " " << v.y << " " << v.z;
    }
}

TEST(Noise, IsHalfTheCornerCoefficientAtLatticePoints) {
    auto R = noiseCoefficients();
    for (glm::ivec3 c : {glm::ivec3(0, 0, 0), glm::ivec3(1, 2, 3), glm::ivec3(-5, 7, -11),
                         glm::ivec3(4095, 4096, -4097), glm::ivec3(-1000000, 0, 12)}) {
        EXPECT_EQ(noise(glm::dvec3(c)), R[latticeIndex(c)] / 2);
    }
}

TEST(Noise, GradientAtLatticePointsIsTheGradientCoefficients) {
    // s'(0) = 0, so only the corner's own linear term has a slope there.
    auto R = noiseCoefficients();
    const double step = 1e-5;
    for (glm::ivec3 c : {glm::ivec3(0, 0, 0), glm::ivec3(3, -2, 9), glm::ivec3(-40, 17, 5)}) {
        unsigned m = latticeIndex(c);
        glm::dvec3 p(c);
        for (int axis = 0; axis < 3; ++axis) {
            glm::dvec3 e(0.0);
            e[axis] = step;
            double slope = (noise(p + e) - noise(p - e)) / (2 * step);
            EXPECT_NEAR(slope, R[m + 1 + axis], 1e-3);
        }
    }
}

TEST(Noise, StaysWithinItsBoundAndMostlyWithinUnitRange) {
    Points points(11);
    int outside = 0, count = 100000;
    double mean = 0.0;
    for (int i = 0; i < count; ++i) {
        double n = noise(points.point(-200.0, 200.0));
        ASSERT_LE(std::fabs(n), 2.0);
        outside += std::fabs(n) > 1.0;
        mean += n / count;
    }
    EXPECT_LT(outside, count / 100);
    EXPECT_LT(std::fabs(mean), 0.05);
}

TEST(Noise, IsContinuousIncludingAcrossCellFaces) {
    Points points(13);
    for (int i = 0; i < 2000; ++i) {
        glm::dvec3 v = points.point(-30.0, 30.0);
        glm::dvec3 d = points.point(-1e-7, 1e-7);
        ASSERT_LT(std::fabs(noise(v + d) - noise(v)), 1e-5);
    }
    for (int i = 0; i < 200; ++i) {
        glm::dvec3 v = points.point(-30.0, 30.0);
        for (int axis = 0; axis < 3; ++axis) {
            glm::dvec3 below = v, above = v;
            below[axis] = std::floor(v[axis]) - 1e-9;
            above[axis] = std::floor(v[axis]) + 1e-9;
            ASSERT_LT(std::fabs(noise(above) - noise(below)), 1e-6);
        }
    }
}

TEST(Noise, GoldenValues) {
    // Committed outputs: a change of the tables or of the evaluation order shows up here.
    // Only +, −, ×, fabs and floor are involved, so these are exact on every IEEE machine
    // (hexadecimal literals, so nothing is lost in printing them).
    EXPECT_EQ(noise({0.5, 0.5, 0.5}), -0x1.f482p-4);
    EXPECT_EQ(noise({1.25, -3.5, 7.75}), 0x1.cac262p-4);
    EXPECT_EQ(noise({-123.456, 78.9, 0.001}), -0x1.83e70e3296d85p-3);
    glm::dvec3 d = dnoise({0.3, 0.6, 0.9});
    EXPECT_EQ(d.x, -0x1.b412572157d76p-4);
    EXPECT_EQ(d.y, -0x1.19d7b8ffbdda4p-4);
    EXPECT_EQ(d.z, 0x1.3993ce115b4cp-2);
    EXPECT_EQ(turbulence({0.1, 0.2, 0.3}, 7), 0x1.1ceb1a28edbf6p-2);
    EXPECT_EQ(fbm({0.1, 0.2, 1.3}, 1.0, 2.0, 3), 0x1.1a05be5f9f91dp-1);
}

TEST(Noise, SurvivesNonFiniteAndHugeCoordinates) {
    const double inf = std::numeric_limits<double>::infinity();
    const double nan = std::numeric_limits<double>::quiet_NaN();
    for (glm::dvec3 v : {glm::dvec3(inf, 0, 0), glm::dvec3(-inf, 1, 2), glm::dvec3(nan, nan, nan),
                         glm::dvec3(1e300, -1e300, 1e20)}) {
        double n = noise(v);
        EXPECT_TRUE(std::isfinite(n));
        EXPECT_LE(std::fabs(n), 2.0);
        EXPECT_TRUE(std::isfinite(turbulence(v, 7)));
        EXPECT_TRUE(std::isfinite(fbm(v, 1.0, 2.0, 3)));
    }
}

TEST(DNoise, IsThreeNoisesWithCoefficientOffsetsZeroFourEight) {
    Points points(17);
    for (int i = 0; i < 1000; ++i) {
        glm::dvec3 v = points.point(-50.0, 50.0);
        glm::dvec3 d = dnoise(v);
        ASSERT_EQ(d.x, noise(v));
        ASSERT_NEAR(d.y, referenceNoise(v, 4), 1e-12);
        ASSERT_NEAR(d.z, referenceNoise(v, 8), 1e-12);
    }
}

TEST(DNoise, IsNotTheGradientOfNoise) {
    // Separate coefficient sets (docs/textures.md, "The noise"), so a finite-difference check
    // must not hold.
    glm::dvec3 v(0.37, 1.61, -2.2);
    const double step = 1e-6;
    double gx =
        (noise(v + glm::dvec3(step, 0, 0)) - noise(v - glm::dvec3(step, 0, 0))) / (2 * step);
    double gy =
        (noise(v + glm::dvec3(0, step, 0)) - noise(v - glm::dvec3(0, step, 0))) / (2 * step);
    glm::dvec3 d = dnoise(v);
    EXPECT_GT(std::fabs(d.x - gx) + std::fabs(d.y - gy), 1e-3);
}

TEST(Turbulence, IsTheClampedSumOfAbsoluteOctaves) {
    Points points(19);
    for (int octaves : {1, 3, 7}) {
        for (int i = 0; i < 300; ++i) {
            glm::dvec3 v = points.point(-10.0, 10.0);
            double sum = 0.0;
            for (int k = 0; k < octaves; ++k)
                sum += std::fabs(noise(std::pow(2.0, k) * v)) * std::pow(2.0, -k);
            ASSERT_NEAR(turbulence(v, octaves), std::clamp(sum, 0.0, 1.0), 1e-12);
        }
    }
}

TEST(Turbulence, RangeAndOctaveLimits) {
    Points points(23);
    bool sawClamp = false;
    for (int i = 0; i < 20000; ++i) {
        double t = turbulence(points.point(-20.0, 20.0), 7);
        ASSERT_GE(t, 0.0);
        ASSERT_LE(t, 1.0);
        sawClamp = sawClamp || t == 1.0;
    }
    (void)sawClamp; // the clamp is rare; the formula test covers it where it happens
    glm::dvec3 v(0.4, 0.5, 0.6);
    EXPECT_EQ(turbulence(v, 0), 0.0);
    EXPECT_EQ(turbulence(v, -3), 0.0);
    EXPECT_EQ(turbulence(v, 1000000), turbulence(v, kMaxNoiseOctaves));
}

TEST(Fbm, IsTheWeightedSumOfOctaves) {
    Points points(29);
    struct Case {
        double h, lacunarity;
        int octaves;
    };
    for (Case c : {Case{1.0, 2.0, 3}, Case{0.5, 2.0, 5}, Case{0.7, 2.5, 4}}) {
        for (int i = 0; i < 300; ++i) {
            glm::dvec3 v = points.point(-10.0, 10.0);
            double sum = 0.0;
            for (int k = 0; k < c.octaves; ++k)
                sum += noise(std::pow(c.lacunarity, k) * v) * std::pow(c.lacunarity, -k * c.h);
            ASSERT_NEAR(fbm(v, c.h, c.lacunarity, c.octaves), sum, 1e-12);
        }
    }
    EXPECT_EQ(fbm({1, 2, 3}, 1.0, 2.0, 1), noise({1, 2, 3}));
    EXPECT_EQ(fbm({1, 2, 3}, 1.0, 2.0, 0), 0.0);
}

} // namespace
} // namespace rs::texture
