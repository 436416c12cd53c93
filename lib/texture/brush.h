// texture: brush (image map) mapping and its effect on the surface (docs/textures.md,
// "Brush coordinates"). The image comes in as a view, so this code does not depend on the image
// library.
//
// Image coordinates: U (0 = left column) and V (0 = top row) in [0, 1], after the doc's U = 1 − u
// flip; column X = ⌊U·width⌋, row Y = ⌊V·height⌋, fractions fx, fy. U = 1 (or V = 1) exactly is
// kept inside the image as X = width − 1 with fx = 1, so a plain lookup reads the last column and
// SOFT blends fully into the wrapped-around neighbour, as it does just below 1.
//
// Decisions of ours (stated in docs/textures.md):
// * frac(x) = x − ⌊x⌋, so REPEAT tiles continue seamlessly across the axes' origin and
//   MIRROR's odd tiles are those with odd ⌊q/s⌋ (negative tiles included).
// * ALTITUDE samples the red channel bilinearly, with or without SOFT (no nearest variant is
//   defined).
// * Images with 1 or 2 channels are grey (+ alpha); with 3 or 4 the first three are RGB.
//   Alpha is never used.
#pragma once

#include "texture/texture.h"

#include <cstdint>
#include <glm/glm.hpp>
#include <optional>
#include <string_view>

namespace rs::texture {

enum class BrushType { Color, Reflect, Filter, Altitude, Specular };
enum class BrushWrap { Flat, WrapX, WrapY, WrapXY };

// The script's keywords, case-insensitive: COLOR, REFLECT, FILTER, ALTITUDE, SPECULAR and
// FLAT, WRAPX, WRAPY, WRAPXY.
std::optional<BrushType> brushTypeFromName(std::string_view name);
std::optional<BrushWrap> brushWrapFromName(std::string_view name);

struct Brush {
    BrushType type = BrushType::Color;
    BrushWrap wrap = BrushWrap::Flat;
    TextureAxes axes; // axesFromAlign(POS, ALIGN, SIZE); BRUSH has no defaults of its own
    bool repeat = false, mirror = false, soft = false;
};

// 8-bit pixels, rows top to bottom, channels interleaved, row stride width·channels.
struct BrushImageView {
    unsigned width = 0, height = 0, channels = 0;
    const std::uint8_t* pixels = nullptr;
};

// (U, V) for a world hit point, or nullopt where the brush does not apply (docs/textures.md).
std::optional<glm::dvec2> brushCoordinates(const Brush& brush, const glm::vec3& hitWorld);

// (U, V) from an object's interpolated mapping coordinates (u, v) (3DS): REPEAT takes frac
// (MIRROR flips odd tiles), otherwise (u, v) outside [0, 1] does not apply.
std::optional<glm::dvec2> brushCoordinatesFromMapping(glm::dvec2 uv, bool repeat, bool mirror);

struct PixelPosition {
    unsigned x = 0, y = 0;
    double fx = 0.0, fy = 0.0;
};

// For an empty image the position is (0, 0, 0, 0).
PixelPosition pixelPosition(glm::dvec2 uv, unsigned width, unsigned height);

// Colour / 255 at the pixel, or with `soft` the bilinear blend of (X, Y), (X+1, Y), (X, Y+1),
// (X+1, Y+1) with neighbours wrapping around the image edges. Black for an empty image.
glm::vec3 sampleBrush(const BrushImageView& image, const PixelPosition& at, bool soft);

// ALTITUDE's (du, dv): differences of the bilinear red/255 one pixel right and one pixel down
// (wrapping).
glm::dvec2 altitudeSlope(const BrushImageView& image, const PixelPosition& at);

// What each type changes (docs/textures.md, "Brushes (BRUSH)"), c = the sample:
//   COLOR     diffuse := c
//   REFLECT   reflect := c, then diffuse := diffuse ⊙ (1 − reflect)
//   FILTER    transpar := c, difftrans := c, then diffuse := diffuse ⊙ (1 − transpar)
//   SPECULAR  specular := c
//   ALTITUDE  N := normalize(N + du·(N × ŷ) − dv·(N × x̂)) with the brush axes x̂, ŷ
// Nothing changes where the brush does not apply or the image is empty.
void applyBrush(const Brush& brush, const BrushImageView& image, const glm::vec3& hitWorld,
                Patch& patch);
// What a brush of this type may do (texture::Effects): only FILTER raises transpar (to the
// picture's colour), only ALTITUDE bends the normal.
Effects effects(BrushType type);
// The same at known image coordinates (e.g. from brushCoordinatesFromMapping).
void applyBrushAt(const Brush& brush, const BrushImageView& image, glm::dvec2 uv, Patch& patch);

} // namespace rs::texture
