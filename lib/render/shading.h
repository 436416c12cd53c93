// render: RayStorm's shading model (spec 3): ambient, diffuse and Phong specular from every
// light with coloured shadows through transparent objects, translucency, reflection,
// refraction with object fog, global fog, BRIGHT surfaces and QUICK mode.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "render/geometry.h"

namespace rs::render {

using Color = glm::vec3;

struct Surface {
    Color ambient, diffuse, specular, difftrans, spectrans, reflect, transpar;
    float refexp, transexp, transluc, refrindex, foglen;
    bool bright;
};

struct Light {
    fb::LightKind kind;
    glm::vec3 position;
    Color color;
    bool shadow;
    float falloff;
    glm::vec3 spotAxis; // unit, from the light to its look point
    float cosAngle;
    float falloffRadius;
    glm::vec3 direction; // directional lights, as given
};

struct World {
    Color background;
    Color ambient;
    float fogLength;
    float fogHeight;
    Color fogColor;
};

// Rays traced, by kind.
struct RayCounts {
    uint64_t primary = 0, shadow = 0, reflected = 0, refracted = 0;
    TraceCounters trace;
    RayCounts& operator+=(const RayCounts& o);
};

// Everything one render job shades with; shared read-only by all threads.
class Shader {
  public:
    Shader(const fb::Scene& scene, const fb::Job& job);

    // The colour seen along a primary ray.
    Color primary(const Ray& ray, RayCounts& counts) const;

  private:
    enum class RayKind { Primary, Reflected, Refracted };

    Color trace(const Ray& ray, int depth, const Color& contribution, bool inside,
                PrimitiveId exclude, RayKind kind, RayCounts& counts, float* distance) const;
    Color shade(const Ray& ray, const Hit& hit, int depth, const Color& contribution, bool inside,
                RayCounts& counts) const;
    // The light that reaches `from` from a light at distance `distance` along `toLight`,
    // filtered by every transparent surface in between; zero when something opaque blocks it.
    Color transmitted(const glm::vec3& from, const glm::vec3& toLight, float distance,
                      PrimitiveId exclude, Color light, RayCounts& counts) const;
    Color background(const Ray& ray) const;
    Color fogHit(const Ray& ray, float distance, const Color& c) const;
    Color fogMiss(const Ray& ray, const Color& c) const;

    SceneGeometry geometry_;
    std::vector<Surface> surfaces_;
    std::vector<Light> lights_; // newest first, the order RayStorm evaluates them in
    World world_;
    bool quick_;
};

// RayStorm's conversion of a colour to bytes (spec 3.9): per channel in the order r, g, b,
// a channel above 255 scales all three down by the same factor; then truncation.
void toBytes(const Color& c, uint8_t out[3]);

} // namespace rs::render
