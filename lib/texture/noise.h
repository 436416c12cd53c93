// texture: lattice value-gradient noise (docs/textures.md, "The noise") shared by the wood,
// marble, bump, fire and hurricane textures and by hypertextures.
//
// Structure as that section gives it: shift by +10^6, integer lattice, a 4096-entry permutation
// hash H[H[H[x] ^ y] ^ z] & 255, a coefficient table R, s-curve weights f²(3 − 2f) and per corner
// the term R[m]/2 + R[m+1]·dx + R[m+2]·dy + R[m+3]·dz. The two tables are our own, generated at
// compile time by a fixed xorshift64* generator (noise.cpp), so they are the same on every machine.
// noise() and dnoise() use only IEEE +, −, × and floor, so their results are bit-identical wherever
// doubles are IEEE and contraction is off (-ffp-contract=off).
#pragma once

#include <cstdint>
#include <glm/glm.hpp>
#include <span>

namespace rs::texture {

inline constexpr int kNoisePermutationSize = 4096;
// Entries 0..266 are read: m ≤ 255 plus offsets up to 11 (dnoise's third set).
inline constexpr int kNoiseCoefficientCount = 267;
// Octave counts above this are clamped: further octaves are far below float precision, and a
// huge count from a script must not stall the renderer.
inline constexpr int kMaxNoiseOctaves = 32;

// The tables, for tests and for anyone who needs to know them. The permutation holds each of
// 0..4095 once; the coefficients are k/32768 − 1 for 16-bit k, i.e. in [−1, 1).
std::span<const std::uint16_t, kNoisePermutationSize> noisePermutation();
std::span<const double, kNoiseCoefficientCount> noiseCoefficients();

// Noise(v): roughly in [−1, 1] (hard bound ±2: ½ + ½ per axis). At a lattice point it is R[m]/2 and
// its gradient there is (R[m+1], R[m+2], R[m+3]). Non-finite or huge coordinates (beyond ±10^15)
// are clamped, so any input is safe.
double noise(const glm::dvec3& v);

// DNoise(v): three noises with the coefficient sets m, m+4 and m+8; dnoise(v).x == noise(v).
// Not the gradient of noise().
glm::dvec3 dnoise(const glm::dvec3& v);

// Turb(v, n) = clamp(Σ_{k<n} |Noise(2^k·v)|·2^−k, 0, 1).
double turbulence(const glm::dvec3& v, int octaves);

// fBm(v, H, λ, n) = Σ_{k<n} Noise(λ^k·v)·λ^(−kH).
double fbm(const glm::dvec3& v, double h, double lacunarity, int octaves);

} // namespace rs::texture
