#include "texture/texture.h"

#include "math/align.h"
#include "texture/names.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>

namespace rs::texture {
namespace {

constexpr std::array<std::string_view, 9> kNames = {
    "checker", "linear", "radial", "wood", "marble", "bump", "stars", "fire", "hurricane"};

constexpr Parameters makeDefaults(std::initializer_list<float> given) {
    Parameters p{};
    std::size_t i = 0;
    for (float v : given) p[i++] = v;
    return p;
}

// Kind order.
constexpr std::array<Parameters, 9> kDefaults = {
    makeDefaults({}),                                                           // checker
    makeDefaults({}),                                                           // linear
    makeDefaults({0, 1}),                                                       // radial
    makeDefaults({0, 0, 255, 0, 0, 0, 0, 0, 0, 7, 7}),                          // wood
    makeDefaults({0, 0, 255, 0, 0, 0, 0, 0, 0, 7}),                             // marble
    makeDefaults({1, 1, 1}),                                                    // bump
    makeDefaults({255, 255, 255, 0.01f}),                                       // stars
    makeDefaults({1, 0, 3, 1, 0.5f, 255, 255, 255, 255, 255, 0, 255, 0, 0, 1}), // fire
    makeDefaults({204, 153, 51, 0, 0, 0, 0, 0, 0, 5, 1, 0.5f, 0.5f, 0.7f, 1}),  // hurricane
};

constexpr std::array<unsigned, 9> kCounts = {9, 9, 11, 11, 10, 3, 4, 15, 15};

using detail::equalsIgnoringCase;

int octaveCount(float v) {
    if (!(v >= 1.0f)) return 0;
    return v >= static_cast<float>(kMaxNoiseOctaves) ? kMaxNoiseOctaves : static_cast<int>(v);
}

glm::dvec3 colourAt(const Parameters& p, int slot) { // slot is 1-based, as in docs/textures.md
    return glm::dvec3(p[slot - 1], p[slot], p[slot + 1]) / 255.0;
}

struct Colours {
    glm::dvec3 diffuse, reflect, transpar;
};

Colours coloursAt(const Parameters& p, int slot) {
    return {colourAt(p, slot), colourAt(p, slot + 3), colourAt(p, slot + 6)};
}

void setColours(Patch& patch, const Colours& c) {
    patch.diffuse = glm::vec3(c.diffuse);
    patch.reflect = glm::vec3(c.reflect);
    patch.transpar = glm::vec3(c.transpar);
}

// value := w·value + (1 − w)·param: w = 1 keeps the object's colour.
glm::vec3 blend(const glm::vec3& value, double w, const glm::dvec3& param) {
    return glm::vec3(w * glm::dvec3(value) + (1.0 - w) * param);
}

void blendColours(Patch& patch, double w, const Colours& c) {
    patch.diffuse = blend(patch.diffuse, w, c.diffuse);
    patch.reflect = blend(patch.reflect, w, c.reflect);
    patch.transpar = blend(patch.transpar, w, c.transpar);
}

// The stars hash multiplies three factors near 10^5, so the product is near 10^15 where a
// double keeps only 1/8 of a unit: its fractional part would be quantised to eighths. It is
// therefore evaluated in double-double (about 106 bits) with error-free transformations,
// which need round-to-nearest doubles and no contraction, and so are the same everywhere.
struct DoubleDouble {
    double hi, lo;
};

DoubleDouble quickTwoSum(double a, double b) { // |a| ≥ |b|
    double s = a + b;
    return {s, b - (s - a)};
}

DoubleDouble twoSum(double a, double b) {
    double s = a + b;
    double bb = s - a;
    return {s, (a - (s - bb)) + (b - bb)};
}

DoubleDouble split(double a) { // Veltkamp: a = hi + lo with 26-bit halves
    double t = 134217729.0 * a;
    double hi = t - (t - a);
    return {hi, a - hi};
}

DoubleDouble twoProduct(double a, double b) {
    double p = a * b;
    DoubleDouble sa = split(a), sb = split(b);
    double err = ((sa.hi * sb.hi - p) + sa.hi * sb.lo + sa.lo * sb.hi) + sa.lo * sb.lo;
    return {p, err};
}

DoubleDouble multiply(DoubleDouble a, DoubleDouble b) {
    DoubleDouble p = twoProduct(a.hi, b.hi);
    return quickTwoSum(p.hi, p.lo + (a.hi * b.lo + a.lo * b.hi));
}

DoubleDouble multiplyAdd(double a, double x, double c) { // a·x + c
    DoubleDouble p = twoProduct(a, x);
    DoubleDouble s = twoSum(p.hi, c);
    return quickTwoSum(s.hi, s.lo + p.lo);
}

// |x − trunc(x)|.
double absoluteFraction(DoubleDouble x) {
    double whole = std::trunc(x.hi);
    double r = (x.hi - whole) + x.lo; // exact difference, then the small tail
    double f = r - std::floor(r);     // x − ⌊x⌋ since `whole` is an integer
    bool negative = x.hi < 0.0 || (x.hi == 0.0 && x.lo < 0.0);
    return negative && f != 0.0 ? 1.0 - f : f;
}

double starHash(const glm::dvec3& p) {
    DoubleDouble a = multiplyAdd(1.23456789, p.x, 98765.4321);
    DoubleDouble b = multiplyAdd(2.3456789, p.y, 87654.321);
    DoubleDouble c = multiplyAdd(3.456789, p.z, 76543.21);
    DoubleDouble product = multiply(multiply(a, b), c);
    if (!std::isfinite(product.hi)) return 1.0; // no star
    return absoluteFraction(product);
}

// Whether fmod(cells, 2) != 0 for a sum of floors: true for odd integers, false for even ones
// (every double of magnitude 2^53 or more is even), true for NaN and infinities (fmod gives NaN).
bool oddCell(double cells) {
    if (!std::isfinite(cells)) return true;
    return std::fabs(cells) < 0x1p53 && (static_cast<int64_t>(cells) & 1) != 0;
}

void checker(const Parameters& P, const glm::dvec3& p, Patch& patch) {
    double cells = std::floor(p.x) + std::floor(p.y) + std::floor(p.z);
    if (oddCell(cells)) setColours(patch, coloursAt(P, 1));
}

void linear(const Parameters& P, const glm::dvec3& h, double sizeY, Patch& patch) {
    double y = 1.0 - h.y / sizeY;
    if (y >= 1.0) return;
    if (y <= 0.0) return setColours(patch, coloursAt(P, 1));
    blendColours(patch, y, coloursAt(P, 1));
}

void radial(const Parameters& P, const glm::dvec3& h, Patch& patch) {
    double r = glm::length(h), start = P[0], end = P[1];
    if (r <= start) return;
    if (r >= end) return setColours(patch, coloursAt(P, 3));
    blendColours(patch, 1.0 - (r - start) / (end - start), coloursAt(P, 3));
}

void wood(const Parameters& P, const glm::dvec3& p, Patch& patch) {
    double g = std::sin(20.0 * turbulence(p, octaveCount(P[9])) + P[10] * p.x) + 1.0;
    blendColours(patch, 1.0 - std::pow(g / 2.0, 0.77), coloursAt(P, 1));
}

void marble(const Parameters& P, const glm::dvec3& p, Patch& patch) {
    blendColours(patch, 1.0 - turbulence(p, octaveCount(P[9])), coloursAt(P, 1));
}

void bump(const Parameters& P, const glm::dvec3& p, Patch& patch) {
    glm::dvec3 n = glm::dvec3(patch.normal) + dnoise(p) * glm::dvec3(P[0], P[1], P[2]);
    double length = glm::length(n);
    if (length > 0.0) patch.normal = glm::vec3(n / length);
}

void stars(const Parameters& P, const glm::dvec3& p, Patch& patch) {
    if (starHash(p) < P[3]) patch.diffuse = glm::vec3(colourAt(P, 1));
}

void fire(const Parameters& P, const glm::dvec3& p, Patch& patch) {
    glm::dvec3 q(p.x, p.y, std::exp(p.z));
    double c = std::fabs(P[0] * fbm(q, 1.0, 2.0, octaveCount(P[2])) + P[1]);
    double height = P[3], amplitude = P[4];
    double v = 0.85 * c + 0.8 * (amplitude - height * (q.z - height));
    glm::dvec3 bottom = colourAt(P, 6), middle = colourAt(P, 9), top = colourAt(P, 12);
    bool transparentTop = P[14] != 0.0f;

    glm::dvec3 added, filter(0.0);
    if (v < 0.0) {
        added = top;
        filter = glm::dvec3(1.0);
    } else if (v > 1.0) {
        added = bottom;
    } else {
        added = top * (1.0 - v) + middle * (2.0 * std::min(v, 1.0 - v)) + bottom * v;
        filter = glm::dvec3(1.0 - v);
    }
    patch.diffuse = glm::vec3(glm::dvec3(patch.diffuse) + added);
    if (transparentTop) patch.transpar = glm::vec3(glm::dvec3(patch.transpar) + filter);
}

void hurricane(const Parameters& P, const glm::dvec3& p, Patch& patch) {
    double radius = P[10], twist = P[11], offset = P[12], scale = P[13];
    glm::dvec3 q = p;
    double rho = std::sqrt(p.x * p.x + p.y * p.y), eye = 1.0;
    if (rho < radius) {
        double t = (radius - rho) / radius;
        double angle = twist * 2.0 * std::numbers::pi * (t * t * t);
        double c = std::cos(angle), s = std::sin(angle);
        q.x = p.x * c - p.y * s;
        q.y = p.x * s + p.y * c;
        if (rho < 0.1 * radius) {
            double e = rho * 10.0 / radius;
            eye = (e * e) * (e * e);
        }
    }
    if (!(eye > 0.0)) return;
    double a = std::fabs(eye * (offset + scale * fbm(q, 1.0, 2.0, octaveCount(P[9]))));
    auto mix = [a](const glm::vec3& value, const glm::dvec3& param) {
        return glm::vec3((1.0 - a) * glm::dvec3(value) + a * param);
    };
    unsigned mask = P[14] >= 1.0f ? static_cast<unsigned>(std::min(P[14], 7.0f)) : 0u;
    Colours c = coloursAt(P, 1);
    if (mask & 1u) patch.diffuse = mix(patch.diffuse, c.diffuse);
    if (mask & 2u) patch.reflect = mix(patch.reflect, c.reflect);
    if (mask & 4u) patch.transpar = mix(patch.transpar, c.transpar);
}

} // namespace

std::optional<Kind> kindFromFileName(std::string_view path) {
    std::size_t slash = path.find_last_of("/\\:");
    std::string_view base = slash == std::string_view::npos ? path : path.substr(slash + 1);
    if (std::size_t dot = base.rfind('.'); dot != std::string_view::npos)
        base = base.substr(0, dot);
    for (std::size_t i = 0; i < kNames.size(); ++i)
        if (equalsIgnoringCase(base, kNames[i])) return static_cast<Kind>(i);
    return std::nullopt;
}

std::span<const std::string_view> knownTextureNames() {
    return kNames;
}

std::string_view textureName(Kind kind) {
    return kNames[static_cast<std::size_t>(kind)];
}

TextureAxes axesFromAlign(glm::vec3 pos, glm::vec3 alignDegrees, glm::vec3 size) {
    glm::dmat3 r = alignRotation(glm::dvec3(alignDegrees));
    // Columns of R are the rotated world axes.
    return {pos, glm::vec3(r[0]), glm::vec3(r[1]), glm::vec3(r[2]), size};
}

glm::dvec3 textureSpacePoint(const TextureAxes& axes, const glm::vec3& hitWorld) {
    glm::dvec3 d = glm::dvec3(hitWorld) - glm::dvec3(axes.pos);
    return {glm::dot(d, glm::dvec3(axes.x)), glm::dot(d, glm::dvec3(axes.y)),
            glm::dot(d, glm::dvec3(axes.z))};
}

const Parameters& defaultParameters(Kind kind) {
    return kDefaults[static_cast<std::size_t>(kind)];
}

Effects effects(Kind kind, const Parameters& P) {
    // A filter parameter only raises transpar when it is above zero: the blends' weights lie in
    // [0, 1] (turbulence is clamped to [0, 1], linear's and radial's ramps and wood's power are
    // too) or, for hurricane's |a|, give (1 − a)·value ≤ 0 beyond 1.
    auto positive = [&](int slot) { // slot is 1-based
        return P[slot - 1] > 0.0f || P[slot] > 0.0f || P[slot + 1] > 0.0f;
    };
    switch (kind) {
    case Kind::Checker:
    case Kind::Linear:
    case Kind::Wood:
    case Kind::Marble:
        return {positive(7), false, true};
    case Kind::Radial:
        return {positive(9), false, true};
    case Kind::Bump:
        return {false, true, false};
    case Kind::Stars:
        return {false, false, true}; // colour only
    case Kind::Fire:
        return {P[14] != 0.0f, false, true}; // adds a filter of up to 1 at the flames' top
    case Kind::Hurricane: {
        unsigned mask = P[14] >= 1.0f ? static_cast<unsigned>(std::min(P[14], 7.0f)) : 0u;
        return {(mask & 4u) != 0 && positive(7), false, mask != 0};
    }
    }
    return {true, true, true};
}

unsigned parameterCount(Kind kind) {
    return kCounts[static_cast<std::size_t>(kind)];
}

Parameters parametersWithDefaults(Kind kind, std::span<const std::optional<float>> given) {
    Parameters p = defaultParameters(kind);
    for (std::size_t i = 0; i < given.size() && i < p.size(); ++i)
        if (given[i]) p[i] = *given[i];
    return p;
}

Parameters parametersWithDefaults(Kind kind, std::span<const float> given) {
    Parameters p = defaultParameters(kind);
    std::copy_n(given.begin(), std::min(given.size(), p.size()), p.begin());
    return p;
}

void apply(Kind kind, const Parameters& params, const TextureAxes& axes, const glm::vec3& hitWorld,
           Patch& patch) {
    auto finite = [](const glm::dvec3& v) {
        return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
    };
    glm::dvec3 h = textureSpacePoint(axes, hitWorld);
    glm::dvec3 p = h / glm::dvec3(axes.size);
    // A point the texture cannot place has no texture value; acting on it would spread NaN
    // through the shading. Radial alone never divides by the axes' lengths.
    if (!finite(h) || (kind != Kind::Radial && !finite(p))) return;
    switch (kind) {
    case Kind::Checker:
        return checker(params, p, patch);
    case Kind::Linear:
        return linear(params, h, axes.size.y, patch);
    case Kind::Radial:
        return radial(params, h, patch);
    case Kind::Wood:
        return wood(params, p, patch);
    case Kind::Marble:
        return marble(params, p, patch);
    case Kind::Bump:
        return bump(params, p, patch);
    case Kind::Stars:
        return stars(params, p, patch);
    case Kind::Fire:
        return fire(params, p, patch);
    case Kind::Hurricane:
        return hurricane(params, p, patch);
    }
}

} // namespace rs::texture
