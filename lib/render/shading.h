// render: RayStorm's shading model (docs/shading.md): ambient, diffuse and Phong specular from
// every light with coloured shadows through transparent objects, translucency, reflection,
// refraction with object fog, global fog, BRIGHT surfaces and QUICK mode.
#pragma once

#include "math/keyframes.h"
#include "render/geometry.h"
#include "schema/vocabulary.h"
#include "texture/brush.h"
#include "texture/texture.h"

#include <cstdint>
#include <glm/vec3.hpp>
#include <vector>

namespace rs::render {

using Color = glm::vec3;

// The attributes shading reads at a hit (schema/vocabulary.h), after brushes and textures have
// had their say.
using Material = vocabulary::SurfaceAttributes;

struct SurfaceTexture {
    texture::Kind kind;
    texture::Parameters parameters;
    texture::TextureAxes axes;
    int32_t actor; // the texture moves with it, or -1
};

struct SurfaceBrush {
    texture::Brush mapping;
    texture::BrushImageView image; // pixels in the mapped scene file
    int32_t actor;
};

struct Surface {
    Material material;
    std::vector<SurfaceBrush> brushes;
    std::vector<SurfaceTexture> textures;
};

struct Light {
    fb::LightKind kind;
    glm::vec3 position;
    Color color;
    float size; // radius of the light's disk, for soft shadows
    bool shadow;
    float falloff;
    glm::vec3 spotAxis; // unit, from the light to its look point
    float cosAngle;
    float falloffRadius;
    glm::vec3 direction; // directional lights, as given
    int32_t actor, lookActor;
    glm::vec3 lookpoint;
};

struct World {
    Color background;
    Color ambient;
    float fogLength;
    float fogHeight;
    Color fogColor;
    texture::BrushImageView backdrop;      // empty when there is none
    texture::BrushImageView reflectionMap; // empty when there is none
};

// Which primary sample a ray belongs to: its pixel (also for the backdrop that shows through
// transparent objects) and its sub-sample, which key its random numbers.
struct PixelPosition {
    uint32_t column = 0, row = 0;
    uint32_t sample = 0;
    uint64_t key = 0; // pixelKey(seed, column, row), set by Shader::primary
};

// An actor's tracks, ready to evaluate at any time.
struct ActorTracks {
    std::vector<Key> position, alignment, size;
};

// How the shader samples area lights.
struct LightSampling {
    uint32_t side = 1;     // DISTRIB SOFTSHADOW: side×side shadow rays per light
    bool jitter = false;   // RANDJIT: a random point in each cell instead of its centre
    bool adaptive = false; // DISTRIB ... ADAPTIVE: refine only where the shadow test differs
    uint64_t seed = 0;
    // Reference renders: one shadow ray per light and primary sample, in a shuffled cell of a
    // referenceSide×referenceSide grid, jittered. 0 = off.
    uint32_t referenceSide = 0;
};

// Rays traced, by kind.
struct RayCounts {
    uint64_t primary = 0, shadow = 0, reflected = 0, refracted = 0;
    // Shadow rays towards an area light that needed no test: nothing lay in the light's cone.
    uint64_t shadowSkipped = 0;
    // Cells of an adaptive area light taken from the traced cells around them.
    uint64_t shadowInferred = 0;
    TraceCounters trace;
    RayCounts& operator+=(const RayCounts& o);
};

struct ShaderOptions {
    // Take the short paths the scene file allows (surfaces rsc found opaque block shadow rays
    // at once, ...). False: the general path everywhere; the pictures are the same, which the
    // tests check.
    bool shortcuts = true;
};

// Everything one render job shades with; shared read-only by all threads.
class Shader {
  public:
    Shader(const fb::SceneFile& file, const fb::Scene& scene, const fb::Job& job,
           const LightSampling& lightSampling, const ShaderOptions& options = {});

    // The colour seen along a primary ray through `pixel`, with everything actors move placed
    // as `pose` says (null: at time 0).
    Color primary(const Ray& ray, PixelPosition pixel, RayCounts& counts,
                  const ScenePose* pose = nullptr) const;

    // Every actor's pose at time t, into `pose` (its storage is reused).
    void poseAt(double t, ScenePose& pose) const;
    // Whether anything in the scene moves at all (then motion blur has something to blur).
    bool hasActors() const { return !actors_.empty(); }

    // The backdrop's colour at a pixel (nearest neighbour, scaled to the picture size), or
    // black without one: what pixels outside the render box show.
    Color backdropAt(PixelPosition pixel) const;

  private:
    enum class RayKind { Primary, Reflected, Refracted };

    // The state a ray carries down the tree.
    struct Path {
        int depth;
        Color contribution;
        bool inside; // flips at every refraction
        PixelPosition pixel;
        const ScenePose* pose;
    };

    // What shading knows at a hit: the point, both normals facing the ray, the material there,
    // the mirrored direction r (k = −d·n) and how far secondary rays start off the surface.
    struct HitFrame {
        SurfacePoint point;
        PrimitiveId self;
        glm::vec3 d, h, g, n, r;
        float k, offset;
        Material s;
    };

    Color trace(const Ray& ray, const Path& path, PrimitiveId exclude, RayKind kind,
                RayCounts& counts, float* distance) const;
    // The colour at a hit: ambient, then direct light from every light, then refraction, then
    // reflection, as RayStorm adds them.
    Color shade(const Ray& ray, const Hit& hit, const Path& path, RayCounts& counts) const;
    // Adds one light's diffuse and Phong share (or translucency from behind), shadows
    // included, to c.
    void direct(const HitFrame& f, uint32_t lightIndex, const Path& path, RayCounts& counts,
                Color& c) const;
    // The colour so far, mixed with what a refracted ray brings (filtered, or fogged inside).
    Color refracted(const HitFrame& f, Color c, const Path& path, RayCounts& counts) const;
    // What a reflected ray brings, scaled by REFLECT.
    Color reflected(const HitFrame& f, const Path& path, RayCounts& counts) const;
    // The surface's attributes at a point, with its brushes and textures applied; they may
    // also bend the shading normal.
    Material materialAt(uint32_t surface, const glm::vec3& point, glm::vec3& normal,
                        const ScenePose* pose) const;
    Color environment(const glm::vec3& direction) const;
    // The light that reaches `from` from a light at distance `distance` along `toLight`,
    // filtered by every transparent surface in between; zero when something opaque blocks it.
    // With a subset, only its primitives can be met.
    Color transmitted(const glm::vec3& from, const glm::vec3& toLight, float distance,
                      PrimitiveId exclude, Color light, RayCounts& counts, const ScenePose* pose,
                      const ShadowSubset* subset = nullptr) const;
    // The light's colour reaching `h`, averaged over its area's samples: fall-off, then
    // shadows (when the light casts them here) towards each sample point.
    Color lightReaching(const Light& light, uint32_t lightIndex, const glm::vec3& h,
                        const glm::vec3& g, const glm::vec3& t, Color colour, bool shadowed,
                        float offset, PrimitiveId self, const Path& path, RayCounts& counts) const;
    // The adaptive area light's refinement over the side×side cells: `aim(k)` places cell k on
    // the disk, `shadow(sample, light)` traces it; `uniform`: every lit cell brings `colour`.
    template <class Aim, class Shadow>
    Color adaptiveArea(uint32_t side, Aim&& aim, Shadow&& shadow, bool uniform, Color colour,
                       RayCounts& counts) const;
    // A light as it stands in `pose`.
    Light lightAt(const Light& light, const ScenePose* pose) const;
    Color fogHit(const Ray& ray, float distance, const Color& c) const;
    Color fogMiss(const Ray& ray, const Color& c) const;

    SceneGeometry geometry_;
    std::vector<Surface> surfaces_;
    std::vector<uint8_t> opaque_; // per surface: 1 where nothing can make it transparent
    bool anyTransparent_ = false;
    uint32_t width_, height_;
    std::vector<Light> lights_; // newest first, the order RayStorm evaluates them in
    std::vector<ActorTracks> actors_;
    World world_;
    LightSampling lightSampling_;
    bool quick_;
    bool shortcuts_;
};

// RayStorm's conversion of a colour to bytes (docs/shading.md, "Colour to bytes"): per channel
// in the order r, g, b, a channel above 255 scales all three down by the same factor; then
// truncation.
void toBytes(const Color& c, uint8_t out[3]);

} // namespace rs::render
