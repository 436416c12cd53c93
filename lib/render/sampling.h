// render: where sub-pixel, light and lens samples go. Every random number is a pure function of
// (job seed, pixel, sample, what it is for), so a picture is the same for any thread count and
// any order of work; without RANDJIT the samples sit at their cell centres.
#pragma once

#include <cmath>
#include <cstdint>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace rs::render {

// What a random number is for; part of its key, so the dimensions never correlate.
enum class SampleUse : uint32_t {
    LensX,
    LensY,
    LightX,
    LightY,
    LensCell,
    LightCell,
    Time,
    LensColumn, // the lens pairing's two permutations and the fine strata within cells
    LensRow,
    LensFineX,
    LensFineY
};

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

// A permutation of [0, count) keyed by `key`, one index at a time: rounds of invertible
// operations on the integers below the next power of two (xor with a key, multiplication by
// an odd number, xor with a right shift), repeated until the result falls below count, which
// keeps it a bijection ("cycle walking"; fewer than two rounds on average).
inline uint32_t permutedIndex(uint32_t index, uint32_t count, uint64_t key) {
    if (count <= 1) return 0;
    uint32_t bits = 32 - static_cast<uint32_t>(__builtin_clz(count - 1));
    uint32_t mask = bits >= 32 ? ~0u : (1u << bits) - 1u;
    uint32_t k0 = static_cast<uint32_t>(key), k1 = static_cast<uint32_t>(key >> 32);
    uint32_t shift = bits > 1 ? bits / 2 : 1;
    uint32_t x = index;
    do {
        x ^= k0 & mask;
        x = (x * 0x9E3779B1u) & mask;
        x ^= x >> shift;
        x = (x + k1) & mask;
        x = (x * 0x85EBCA6Bu) & mask;
        x ^= x >> shift;
        x ^= (k0 >> 7) & mask;
        x = (x * 0xC2B2AE35u) & mask;
        x ^= x >> shift;
    } while (x >= count);
    return x;
}

// Which cell of an n×n grid sample `s` of a pixel uses for a second dimension (light or lens):
// a pseudo-random permutation keyed by the pixel, so the grid positions of the pixel's sub-rays
// and their light or lens cells are independent of each other.
inline uint32_t shuffledCell(uint32_t s, uint32_t count, uint64_t seed, uint32_t x, uint32_t y,
                             SampleUse use) {
    uint64_t h = mixBits(mixBits(seed ^ (uint64_t{x} << 32 | y)) ^ static_cast<uint64_t>(use));
    return permutedIndex(s, count, h);
}

// The point of a square lens, in [−1, 1]², that sub-ray (i, j) of a pixel's n×n grid looks
// through. Its lens cell is (πx(j), πy(i)) for two permutations keyed by the pixel: every lens
// cell is used once, and the pairs (sub-ray column, lens column) and (sub-ray row, lens row)
// each cover their n×n grid once, so the blur, which shifts a sub-ray's image by its lens
// coordinate along the same axis, is sampled as evenly as the pixel is (docs/sampling.md).
// With jitter the point is random within its cell and multi-jittered (Chiu, Shirley and Wang
// 1994): the n points of a lens column lie in distinct n-ths of the column's width, so the n²
// points also cover n² strata along each axis. Without jitter, the cell's centre.
inline glm::dvec2 lensPoint(uint32_t i, uint32_t j, uint32_t n, uint64_t key, bool jitter) {
    auto keyFor = [&](SampleUse use, uint32_t extra) {
        return mixBits(key ^ (uint64_t{static_cast<uint32_t>(use)} << 32 | extra));
    };
    uint32_t column = permutedIndex(j, n, keyFor(SampleUse::LensColumn, 0));
    uint32_t row = permutedIndex(i, n, keyFor(SampleUse::LensRow, 0));
    double u = 0.5, v = 0.5;
    if (jitter) {
        uint32_t s = j * n + i;
        uint32_t fineX = permutedIndex(row, n, keyFor(SampleUse::LensFineX, column));
        uint32_t fineY = permutedIndex(column, n, keyFor(SampleUse::LensFineY, row));
        u = (fineX + random01(key, s, 0, SampleUse::LensX)) / n;
        v = (fineY + random01(key, s, 0, SampleUse::LensY)) / n;
    }
    return {2.0 * (column + u) / n - 1.0, 2.0 * (row + v) / n - 1.0};
}

} // namespace rs::render
