// texture: the built-in Imagine textures that IMTEXTURE selects by file name (docs/textures.md,
// the native hurricane included), the noise they use (noise.h) and brush mapping (brush.h).
// Pure functions of their arguments; apply() allocates nothing and may run on any thread.
//
// How a texture sees the hit (docs/textures.md, "How a texture sees the hit point"):
// h = ((H − pos)·x̂, (H − pos)·ŷ, (H − pos)·ẑ) relative to the texture axes, not divided by the
// axis lengths; most textures then use p = h ⊘ size. Colour parameters are typed 0..255 and
// divided by 255 where used.
//
// Parameters (Pk as in IMTEXTURE P1..P16; unlisted slots are unused and default to 0):
//   checker   9  P1-3 colour, P4-6 reflect, P7-9 filter (all 0). Odd cells of
//                ⌊p.x⌋+⌊p.y⌋+⌊p.z⌋ take the parameter colours; even cells keep the object's.
//   linear    9  as checker. Blend from the object's colours at h.y ≤ 0 to the parameter
//                colours at h.y ≥ size.y.
//   radial    11 P1 start radius (0), P2 end radius (1), P3-5 colour, P6-8 reflect, P9-11
//                filter (0). r = |h| in world units; blend from r ≤ P1 (object) to r ≥ P2.
//   wood      11 P1-3 colour (0,0,255), P4-6 reflect, P7-9 filter (0), P10 octaves (7), P11
//                frequency (7). w = 1 − ((sin(20·Turb(p, P10) + P11·p.x) + 1)/2)^0.77.
//   marble    10 P1-3 colour (0,0,255), P4-6 reflect, P7-9 filter (0), P10 octaves (7).
//                w = 1 − Turb(p, P10).
//   bump      3  P1-3 amplitude along x, y, z (1,1,1). N += DNoise(p) ⊙ P1-3, renormalised.
//   stars     4  P1-3 colour (255,255,255), P4 density (0.01). Colour where the doc's hash
//                of p is < P4; evaluated in double-double, because in plain double its
//                fractional part is quantised to eighths (density 0.01 would give 12 %).
//   fire      15 P1 chaos scale (1), P2 chaos offset (0), P3 octaves (3), P4 flame height
//                (1), P5 flame amplitude (0.5), P6-8 bottom colour (255,255,255), P9-11
//                middle (255,255,0), P12-14 top (255,0,0), P15 transparent top (1 = on).
//                Adds colours (use a black object); flames rise along texture z.
//   hurricane 15 Native-only in the original (its parameter block has three colours, three
//                enable flags and five numbers, 17 values), mapped onto IMTEXTURE here as:
//                P1-3 diffuse colour (204,153,51 = 0.8,0.6,0.2), P4-6 reflect colour (0),
//                P7-9 filter colour (0), P10 octaves (5), P11 radius (1), P12 twist (0.5),
//                P13 offset (0.5), P14 scale (0.7), P15 channel mask (1): bit 0 diffuse,
//                bit 1 reflect, bit 2 filter, the three enable flags in one number. Works
//                on p = h ⊘ size like the native texture's pre-divided point.
// Blends are value := w·value + (1 − w)·param/255 for diffuse, reflect and transpar alike.
// Octave counts are truncated towards zero and clamped to [0, kMaxNoiseOctaves].
// A point a texture cannot place (a hit that is not finite, or for all but radial an axis of
// length 0, as an actor's size passing through 0 gives) leaves the patch unchanged.
#pragma once

#include "texture/noise.h"

#include <array>
#include <glm/glm.hpp>
#include <optional>
#include <span>
#include <string_view>

namespace rs::texture {

enum class Kind { Checker, Linear, Radial, Wood, Marble, Bump, Stars, Fire, Hurricane };

inline constexpr int kParameterSlots = 16;
using Parameters = std::array<float, kParameterSlots>;

// The texture a file name stands for: its base name without directory (`/`, `\` or an
// AmigaDOS `volume:`) and without its last extension, compared case-insensitively.
// "/textures/checker.itx", "checker.itx" and "CHECKER" all give Checker.
std::optional<Kind> kindFromFileName(std::string_view path);
// Lower-case names in Kind order, for "unknown texture" messages.
std::span<const std::string_view> knownTextureNames();
std::string_view textureName(Kind kind);

// Texture (and brush) axes: the module defaults are origin, identity and lengths 32.
struct TextureAxes {
    glm::vec3 pos{0.0f};
    glm::vec3 x{1.0f, 0.0f, 0.0f}, y{0.0f, 1.0f, 0.0f}, z{0.0f, 0.0f, 1.0f};
    glm::vec3 size{32.0f, 32.0f, 32.0f};
};

// Axes = world axes rotated forward by alignRotation(ALIGN): x̂ = R·e_x, ...
// (docs/animation.md, "Rotations (ALIGN)").
TextureAxes axesFromAlign(glm::vec3 pos, glm::vec3 alignDegrees, glm::vec3 size);

// h: the hit point relative to the axes, not divided by the lengths.
glm::dvec3 textureSpacePoint(const TextureAxes& axes, const glm::vec3& hitWorld);

// All 16 slots, unused ones 0.
const Parameters& defaultParameters(Kind kind);
unsigned parameterCount(Kind kind);
// Slots given in the script replace the defaults; the others keep the texture's own. `given`
// beyond 16 entries is ignored.
Parameters parametersWithDefaults(Kind kind, std::span<const std::optional<float>> given);
// For positional P1..Pn: the first given.size() slots are given.
Parameters parametersWithDefaults(Kind kind, std::span<const float> given);

// The surface attributes a texture or brush sees, as internal floats (1.0 = byte 255).
// One struct for both because the renderer applies brushes and then textures to the same
// scratch surface. Imagine textures change normal, diffuse, reflect and transpar only;
// specular and difftrans are changed by brushes alone.
struct Patch {
    glm::vec3 normal{0.0f, 0.0f, 1.0f}; // unit, facing the viewer
    glm::vec3 diffuse{0.0f}, reflect{0.0f}, transpar{0.0f};
    glm::vec3 specular{0.0f};
    glm::vec3 difftrans{0.0f};
};

void apply(Kind kind, const Parameters& params, const TextureAxes& axes, const glm::vec3& hitWorld,
           Patch& patch);

// What apply() may do to a surface, for the compiler to decide what each surface needs of the
// renderer (lib/lower). `filter`: a transpar channel can come out above both zero and what came
// in (false: every channel leaves at most max(its value, 0), or NaN); `normal`: the shading
// normal can bend; `colour`: a colour attribute (diffuse, reflect, transpar, specular or
// difftrans) can change.
struct Effects {
    bool filter = false;
    bool normal = false;
    bool colour = false;
};
Effects effects(Kind kind, const Parameters& params);

} // namespace rs::texture
