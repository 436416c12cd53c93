// render: where sub-pixel, light and lens samples go. Every random number is a pure function of
// (job seed, pixel, sample, what it is for), so a picture is the same for any thread count and
// any order of work; without RANDJIT the samples sit at their cell centres.
#pragma once

#include <cmath>
#include <cstdint>
#include <glm/vec2.hpp>

namespace rs::render {

// What a random number is for; part of its key, so the dimensions never correlate.
enum class SampleUse : uint32_t { LensX, LensY, LightX, LightY, LensCell, LightCell, Time };

// splitmix64's finaliser: a bijection with good avalanche, cheap enough per sample.
inline uint64_t mixBits(uint64_t z) {
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}

// The part of a random number's key that depends on the seed and the pixel only, worked out
// once per pixel.
inline uint64_t pixelKey(uint64_t seed, uint32_t x, uint32_t y) {
    return mixBits(mixBits(seed + 0x9E3779B97F4A7C15ull) ^ (uint64_t{x} << 32 | y));
}

// A uniform number in [0, 1) for this key.
inline float random01(uint64_t pixel, uint32_t sample, uint32_t light, SampleUse use) {
    uint64_t h = mixBits(pixel ^ (uint64_t{sample} << 32 | light));
    h = mixBits(h ^ static_cast<uint64_t>(use));
    return static_cast<float>(h >> 40) * (1.0f / 16777216.0f);
}

inline float random01(uint64_t seed, uint32_t x, uint32_t y, uint32_t sample, uint32_t light,
                      SampleUse use) {
    return random01(pixelKey(seed, x, y), sample, light, use);
}

// A point of the unit disk for cell (i, j) of an n×n grid over the square, with the cell
// offset (u, v) in [0,1)²: Shirley and Chiu's concentric map, which keeps the cells' areas equal,
// so stratified squares become stratified disk samples.
inline glm::vec2 diskPoint(uint32_t i, uint32_t j, uint32_t n, float u, float v) {
    float a = 2.0f * (i + u) / n - 1.0f, b = 2.0f * (j + v) / n - 1.0f;
    if (a == 0.0f && b == 0.0f) return {0.0f, 0.0f};
    constexpr float kQuarter = 0.78539816339744831f;
    float r, phi;
    if (a * a > b * b) {
        r = a;
        phi = kQuarter * (b / a);
    } else {
        r = b;
        phi = 2.0f * kQuarter - kQuarter * (a / b);
    }
    return {r * std::cos(phi), r * std::sin(phi)};
}

// Which cell of an n×n grid sample `s` of a pixel uses for a second dimension (light or lens):
// a fixed shuffle keyed by the pixel, so the grid positions of the pixel's sub-rays and their
// light or lens cells do not line up.
inline uint32_t shuffledCell(uint32_t s, uint32_t count, uint64_t seed, uint32_t x, uint32_t y,
                             SampleUse use) {
    // An affine map s ↦ (a·s + b) mod count with a odd and coprime to count is a permutation.
    uint64_t h = mixBits(mixBits(seed ^ (uint64_t{x} << 32 | y)) ^ static_cast<uint64_t>(use));
    uint32_t b = static_cast<uint32_t>(h % count);
    uint32_t a = static_cast<uint32_t>((h >> 32) % count) | 1u;
    auto gcd = [](uint32_t p, uint32_t q) {
        while (q) {
            uint32_t t = p % q;
            p = q;
            q = t;
        }
        return p;
    };
    while (gcd(a, count) != 1) a += 2;
    return static_cast<uint32_t>((uint64_t{a} * s + b) % count);
}

} // namespace rs::render
