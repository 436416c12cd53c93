#include "texture/noise.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace rs::texture {
namespace {

// xorshift64* (Marsaglia's xorshift with a multiplicative output step). Only integer
// arithmetic, evaluated by the compiler, so the tables cannot differ between machines.
class TableGenerator {
  public:
    constexpr explicit TableGenerator(std::uint64_t seed) : state_(seed) {}
    constexpr std::uint32_t next() {
        state_ ^= state_ >> 12;
        state_ ^= state_ << 25;
        state_ ^= state_ >> 27;
        return static_cast<std::uint32_t>((state_ * 0x2545F4914F6CDD1DULL) >> 32);
    }

  private:
    std::uint64_t state_;
};

constexpr std::array<std::uint16_t, kNoisePermutationSize> makePermutation() {
    std::array<std::uint16_t, kNoisePermutationSize> table{};
    for (int i = 0; i < kNoisePermutationSize; ++i) table[i] = static_cast<std::uint16_t>(i);
    // Fisher–Yates from the top, unbiased (the index range shrinks with i).
    TableGenerator gen(0x5261795374726D31ULL);
    for (int i = kNoisePermutationSize - 1; i > 0; --i) {
        int j = static_cast<int>(gen.next() % static_cast<std::uint32_t>(i + 1));
        std::uint16_t t = table[i];
        table[i] = table[j];
        table[j] = t;
    }
    return table;
}

constexpr std::array<double, kNoiseCoefficientCount> makeCoefficients() {
    std::array<double, kNoiseCoefficientCount> table{};
    TableGenerator gen(0x4E6F697365436F65ULL);
    // 16-bit values like the original's table: k/32768 − 1 is exact in float and double.
    for (auto& r : table) r = static_cast<double>(gen.next() >> 16) / 32768.0 - 1.0;
    return table;
}

constexpr auto kPermutation = makePermutation();
constexpr auto kCoefficients = makeCoefficients();

constexpr double kShift = 1e6;
constexpr double kCoordinateLimit = 1e15;

struct Axis {
    unsigned lo, hi; // lattice indices of the two corners, & 4095
    double f;        // offset from the lower corner, in [0, 1)
    double s;        // s-curve weight of the upper corner
};

inline Axis latticeAxis(double x) {
    x += kShift;
    // Keeps floor() exact and the integer conversion defined; NaN lands on the lower limit.
    if (!(x > -kCoordinateLimit)) x = -kCoordinateLimit;
    if (!(x < kCoordinateLimit)) x = kCoordinateLimit;
    double corner = std::floor(x);
    auto i = static_cast<std::int64_t>(corner);
    double f = x - corner;
    return {static_cast<unsigned>(i & 4095), static_cast<unsigned>((i + 1) & 4095), f,
            f * f * (3.0 - 2.0 * f)};
}

// Sums the corner terms for `Sets` coefficient sets (offsets 0, 4, 8) in one lattice walk.
template <int Sets> inline std::array<double, Sets> latticeNoise(const glm::dvec3& v) {
    Axis ax = latticeAxis(v.x), ay = latticeAxis(v.y), az = latticeAxis(v.z);
    const unsigned xs[2] = {ax.lo, ax.hi}, ys[2] = {ay.lo, ay.hi}, zs[2] = {az.lo, az.hi};
    const double wx[2] = {1.0 - ax.s, ax.s}, wy[2] = {1.0 - ay.s, ay.s}, wz[2] = {1.0 - az.s, az.s};
    const double dx[2] = {ax.f, ax.f - 1.0}, dy[2] = {ay.f, ay.f - 1.0}, dz[2] = {az.f, az.f - 1.0};

    std::array<double, Sets> sum{};
    for (int a = 0; a < 2; ++a) {
        unsigned hx = kPermutation[xs[a]];
        for (int b = 0; b < 2; ++b) {
            unsigned hxy = kPermutation[hx ^ ys[b]];
            double wab = wx[a] * wy[b];
            for (int c = 0; c < 2; ++c) {
                unsigned m = kPermutation[hxy ^ zs[c]] & 255;
                double w = wab * wz[c];
                for (int k = 0; k < Sets; ++k) {
                    const double* r = &kCoefficients[m + 4 * k];
                    sum[k] += w * (r[0] * 0.5 + r[1] * dx[a] + r[2] * dy[b] + r[3] * dz[c]);
                }
            }
        }
    }
    return sum;
}

inline int clampOctaves(int octaves) {
    return std::clamp(octaves, 0, kMaxNoiseOctaves);
}

} // namespace

std::span<const std::uint16_t, kNoisePermutationSize> noisePermutation() {
    return kPermutation;
}

std::span<const double, kNoiseCoefficientCount> noiseCoefficients() {
    return kCoefficients;
}

double noise(const glm::dvec3& v) {
    return latticeNoise<1>(v)[0];
}

glm::dvec3 dnoise(const glm::dvec3& v) {
    auto n = latticeNoise<3>(v);
    return {n[0], n[1], n[2]};
}

double turbulence(const glm::dvec3& v, int octaves) {
    double sum = 0.0, scale = 1.0;
    for (int k = 0, n = clampOctaves(octaves); k < n; ++k) {
        sum += std::fabs(noise(scale * v)) / scale;
        scale *= 2.0;
    }
    return std::clamp(sum, 0.0, 1.0);
}

double fbm(const glm::dvec3& v, double h, double lacunarity, int octaves) {
    // With the textures' H = 1, λ = 2 the octave weight is 2^−k exactly.
    const double step = std::pow(lacunarity, -h);
    double sum = 0.0, scale = 1.0, weight = 1.0;
    for (int k = 0, n = clampOctaves(octaves); k < n; ++k) {
        sum += noise(scale * v) * weight;
        scale *= lacunarity;
        weight *= step;
    }
    return sum;
}

} // namespace rs::texture
