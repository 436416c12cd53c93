#include "texture/brush.h"

#include "texture/names.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace rs::texture {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

using detail::equalsIgnoringCase;

template <class E, std::size_t N>
std::optional<E> lookUp(const std::array<std::string_view, N>& names, std::string_view name) {
    for (std::size_t i = 0; i < N; ++i)
        if (equalsIgnoringCase(name, names[i])) return static_cast<E>(i);
    return std::nullopt;
}

constexpr std::array<std::string_view, 5> kTypeNames = {"color", "reflect", "filter", "altitude",
                                                        "specular"};
constexpr std::array<std::string_view, 4> kWrapNames = {"flat", "wrapx", "wrapy", "wrapxy"};

double frac(double x) {
    return x - std::floor(x);
}

bool oddTile(double x) {
    return std::fmod(std::floor(x), 2.0) != 0.0;
}

// u₀ (or v₀) under REPEAT: 1 − frac, or with MIRROR frac in even tiles and 1 − frac in odd.
double repeated(double t, bool mirror) {
    double f = frac(t);
    if (mirror && !oddTile(t)) return f;
    return 1.0 - f;
}

struct Unflipped {
    double u, v;
};

std::optional<Unflipped> flat(const glm::dvec3& q, const glm::dvec3& s, bool repeat, bool mirror) {
    if (repeat) return Unflipped{repeated(q.x / s.x, mirror), repeated(q.y / s.y, mirror)};
    if (std::fabs(q.x) > s.x || std::fabs(q.y) > s.y || std::fabs(q.z) > s.z) return std::nullopt;
    return Unflipped{1.0 - (q.x + s.x) / (2.0 * s.x), 1.0 - (q.y + s.y) / (2.0 * s.y)};
}

// Around the brush y axis; WRAPX passes q and s with x and y swapped.
std::optional<Unflipped> cylindrical(const glm::dvec3& q, const glm::dvec3& s, bool repeat,
                                     bool mirror) {
    if (std::fabs(q.x) > s.x || std::fabs(q.z) > s.z) return std::nullopt;
    double v;
    if (repeat) {
        v = repeated(q.y / s.y, mirror);
    } else {
        if (q.y > s.y || q.y < 0.0) return std::nullopt;
        v = 1.0 - q.y / s.y;
    }
    // On the axis the cosine is 0/0; the "out of range" answer 0.5 covers that too
    // (docs/textures.md, "Brush coordinates").
    double cosine = q.x / std::sqrt(q.x * q.x + q.z * q.z);
    double u = cosine >= -1.0 && cosine <= 1.0 ? std::acos(cosine) / kTwoPi : 0.5;
    if (q.z > 0.0) u = 1.0 - u;
    return Unflipped{u, v};
}

std::optional<Unflipped> spherical(const glm::dvec3& q, const glm::dvec3& s) {
    if (std::fabs(q.x) < s.x && std::fabs(q.y) < s.y && std::fabs(q.z) < s.z) return std::nullopt;
    double length = glm::length(q);
    if (!(length > 0.0)) return std::nullopt;
    glm::dvec3 n = q / length;
    double v = std::acos(std::clamp(n.y, -1.0, 1.0)) / std::numbers::pi;
    if (n.x == 0.0 && n.z == 0.0) return Unflipped{0.0, v}; // a pole
    double cosine = n.x / std::sin(std::numbers::pi * v);
    double t = cosine > 1.0 ? 0.0 : cosine < -1.0 ? 0.5 : std::acos(cosine) / kTwoPi;
    return Unflipped{n.z > 0.0 ? 1.0 - t : t, v};
}

std::optional<glm::dvec2> flipped(std::optional<Unflipped> c) {
    // Also rejects NaN from degenerate sizes.
    if (!c || !(c->u >= 0.0) || !(c->v >= 0.0)) return std::nullopt;
    return glm::dvec2(1.0 - c->u, c->v);
}

void axisPosition(double t, unsigned n, unsigned& index, double& fraction) {
    double x = std::clamp(t, 0.0, 1.0) * n;
    if (!(x >= 0.0)) x = 0.0;
    double whole = std::floor(x);
    if (whole >= n) { // t = 1: the far edge of the last pixel
        index = n - 1;
        fraction = x - (n - 1);
    } else {
        index = static_cast<unsigned>(whole);
        fraction = x - whole;
    }
}

// Indices wrap, so a position from another image size cannot read outside this one.
glm::dvec3 pixel(const BrushImageView& image, unsigned x, unsigned y) {
    const std::uint8_t* p =
        image.pixels +
        (static_cast<std::size_t>(y % image.height) * image.width + x % image.width) *
            image.channels;
    if (image.channels >= 3) return glm::dvec3(p[0], p[1], p[2]);
    return glm::dvec3(p[0]);
}

double red(const BrushImageView& image, unsigned x, unsigned y) {
    return image.pixels[(static_cast<std::size_t>(y % image.height) * image.width +
                         x % image.width) *
                        image.channels] /
           255.0;
}

double bilinearRed(const BrushImageView& image, unsigned x, unsigned y, double fx, double fy) {
    return (1.0 - fx) * (1.0 - fy) * red(image, x, y) + fx * (1.0 - fy) * red(image, x + 1, y) +
           (1.0 - fx) * fy * red(image, x, y + 1) + fx * fy * red(image, x + 1, y + 1);
}

bool empty(const BrushImageView& image) {
    return image.width == 0 || image.height == 0 || image.channels == 0 || !image.pixels;
}

} // namespace

std::optional<BrushType> brushTypeFromName(std::string_view name) {
    return lookUp<BrushType>(kTypeNames, name);
}

std::optional<BrushWrap> brushWrapFromName(std::string_view name) {
    return lookUp<BrushWrap>(kWrapNames, name);
}

std::optional<glm::dvec2> brushCoordinates(const Brush& brush, const glm::vec3& hitWorld) {
    glm::dvec3 q = textureSpacePoint(brush.axes, hitWorld);
    glm::dvec3 s(brush.axes.size);
    switch (brush.wrap) {
    case BrushWrap::Flat:
        return flipped(flat(q, s, brush.repeat, brush.mirror));
    case BrushWrap::WrapY:
        return flipped(cylindrical(q, s, brush.repeat, brush.mirror));
    case BrushWrap::WrapX:
        return flipped(cylindrical({q.y, q.x, q.z}, {s.y, s.x, s.z}, brush.repeat, brush.mirror));
    case BrushWrap::WrapXY:
        return flipped(spherical(q, s));
    }
    return std::nullopt;
}

std::optional<glm::dvec2> brushCoordinatesFromMapping(glm::dvec2 uv, bool repeat, bool mirror) {
    if (repeat) {
        // repeated() yields 1 − frac without MIRROR; mapping coordinates take frac itself.
        auto tile = [mirror](double t) { return mirror ? repeated(t, true) : frac(t); };
        return flipped(Unflipped{tile(uv.x), tile(uv.y)});
    }
    if (!(uv.x >= 0.0 && uv.x <= 1.0 && uv.y >= 0.0 && uv.y <= 1.0)) return std::nullopt;
    return flipped(Unflipped{uv.x, uv.y});
}

PixelPosition pixelPosition(glm::dvec2 uv, unsigned width, unsigned height) {
    PixelPosition at;
    if (width == 0 || height == 0) return at;
    axisPosition(uv.x, width, at.x, at.fx);
    axisPosition(uv.y, height, at.y, at.fy);
    return at;
}

glm::vec3 sampleBrush(const BrushImageView& image, const PixelPosition& at, bool soft) {
    if (empty(image)) return glm::vec3(0.0f);
    if (!soft) return glm::vec3(pixel(image, at.x, at.y) / 255.0);
    unsigned x1 = (at.x + 1) % image.width, y1 = (at.y + 1) % image.height;
    glm::dvec3 c = (1.0 - at.fx) * (1.0 - at.fy) * pixel(image, at.x, at.y) +
                   at.fx * (1.0 - at.fy) * pixel(image, x1, at.y) +
                   (1.0 - at.fx) * at.fy * pixel(image, at.x, y1) +
                   at.fx * at.fy * pixel(image, x1, y1);
    return glm::vec3(c / 255.0);
}

glm::dvec2 altitudeSlope(const BrushImageView& image, const PixelPosition& at) {
    if (empty(image)) return glm::dvec2(0.0);
    double a = bilinearRed(image, at.x, at.y, at.fx, at.fy);
    return {bilinearRed(image, at.x + 1, at.y, at.fx, at.fy) - a,
            bilinearRed(image, at.x, at.y + 1, at.fx, at.fy) - a};
}

Effects effects(BrushType type) {
    switch (type) {
    case BrushType::Filter:
        return {true, false, true};
    case BrushType::Altitude:
        return {false, true, false};
    case BrushType::Color:
    case BrushType::Reflect:
    case BrushType::Specular:
        return {false, false, true};
    }
    return {true, true, true};
}

void applyBrush(const Brush& brush, const BrushImageView& image, const glm::vec3& hitWorld,
                Patch& patch) {
    if (empty(image)) return;
    if (auto uv = brushCoordinates(brush, hitWorld)) applyBrushAt(brush, image, *uv, patch);
}

void applyBrushAt(const Brush& brush, const BrushImageView& image, glm::dvec2 uv, Patch& patch) {
    if (empty(image)) return;
    PixelPosition at = pixelPosition(uv, image.width, image.height);
    if (brush.type == BrushType::Altitude) {
        glm::dvec2 slope = altitudeSlope(image, at);
        glm::dvec3 n(patch.normal);
        glm::dvec3 tilted = n + slope.x * glm::cross(n, glm::dvec3(brush.axes.y)) -
                            slope.y * glm::cross(n, glm::dvec3(brush.axes.x));
        double length = glm::length(tilted);
        if (length > 0.0) patch.normal = glm::vec3(tilted / length);
        return;
    }
    glm::vec3 c = sampleBrush(image, at, brush.soft);
    switch (brush.type) {
    case BrushType::Color:
        patch.diffuse = c;
        break;
    case BrushType::Reflect:
        patch.reflect = c;
        patch.diffuse *= glm::vec3(1.0f) - patch.reflect;
        break;
    case BrushType::Filter:
        patch.transpar = c;
        patch.difftrans = c;
        patch.diffuse *= glm::vec3(1.0f) - patch.transpar;
        break;
    case BrushType::Specular:
        patch.specular = c;
        break;
    case BrushType::Altitude:
        break;
    }
}

} // namespace rs::texture
