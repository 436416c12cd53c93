#include "render/shading.h"

#include "render/sampling.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <glm/exponential.hpp>
#include <glm/geometric.hpp>
#include <limits>

namespace rs::render {

namespace {

using tolerance::kZero;
constexpr int kMaxDepth = 6;                  // no secondary rays from a hit at this depth
constexpr float kContributionCutoff = 0.002f; // rays that add less than this are not traced
constexpr float kInfinity = std::numeric_limits<float>::infinity();

bool anyAbove(const Color& c, float limit) {
    return c.r > limit || c.g > limit || c.b > limit;
}

texture::BrushImageView pictureView(const fb::SceneFile& file, int64_t index) {
    if (index < 0 || !file.pictures()) return {};
    const fb::Picture& p = *file.pictures()->Get(static_cast<flatbuffers::uoffset_t>(index));
    return {p.width(), p.height(), p.channels(), p.pixels()->data()};
}

texture::TextureAxes unpack(const fb::Axes& a) {
    return {toGlm(*a.position()), toGlm(*a.x()), toGlm(*a.y()), toGlm(*a.z()), toGlm(*a.size())};
}

Surface unpack(const fb::SceneFile& file, const fb::Surface& s) {
    Surface out;
    // Every attribute of the vocabulary, under its own name.
#define RS_UNPACK_COLOUR(member, keyword, value) out.material.member = toGlm(*s.member());
    RS_SURFACE_COLOURS(RS_UNPACK_COLOUR)
#undef RS_UNPACK_COLOUR
#define RS_UNPACK_VALUE(member, ...) out.material.member = s.member();
    RS_SURFACE_NUMBERS(RS_UNPACK_VALUE)
    RS_SURFACE_SWITCHES(RS_UNPACK_VALUE)
#undef RS_UNPACK_VALUE
    if (s.brushes())
        for (const fb::Brush* b : *s.brushes()) {
            texture::Brush m;
            m.type = static_cast<texture::BrushType>(b->type());
            m.wrap = static_cast<texture::BrushWrap>(b->wrap());
            m.axes = unpack(*b->axes());
            m.repeat = b->repeat(), m.mirror = b->mirror(), m.soft = b->soft();
            out.brushes.push_back({m, pictureView(file, b->picture()), b->actor()});
        }
    if (s.textures())
        for (const fb::Texture* t : *s.textures()) {
            SurfaceTexture st{
                static_cast<texture::Kind>(t->kind()), {}, unpack(*t->axes()), t->actor()};
            for (int k = 0; k < texture::kParameterSlots; ++k)
                st.parameters[k] = t->parameters()->Get(k);
            out.textures.push_back(st);
        }
    return out;
}

Light unpack(const fb::Light& l) {
    Light out{};
    out.kind = l.kind();
    out.position = toGlm(*l.position());
    out.color = toGlm(*l.color());
    out.size = l.size();
    out.shadow = l.shadow();
    out.falloff = l.falloff();
    out.lookpoint = toGlm(*l.lookpoint());
    glm::vec3 axis = out.lookpoint - out.position;
    float len = glm::length(axis);
    out.spotAxis = len > 0.0f ? axis / len : glm::vec3(0.0f, 0.0f, 1.0f);
    out.actor = l.actor();
    out.lookActor = l.lookpoint_actor();
    out.cosAngle = l.cos_angle();
    out.falloffRadius = l.falloff_radius();
    out.direction = toGlm(*l.direction());
    return out;
}

// The length of the part of a ray segment [0, length) that lies in the fog half-space
// y < height.
float lengthInFog(const Ray& ray, float length, float height) {
    float sy = ray.origin.y, dy = ray.direction.y;
    if (dy == 0.0f) return sy < height ? length : 0.0f;
    float cross = (height - sy) / dy; // where the ray meets the fog's top
    if (dy < 0.0f) {
        float enter = cross > 0.0f ? cross : 0.0f;
        return length > enter ? length - enter : 0.0f;
    }
    if (cross <= 0.0f) return 0.0f;
    return length < cross ? length : cross;
}

} // namespace

RayCounts& RayCounts::operator+=(const RayCounts& o) {
    primary += o.primary, shadow += o.shadow, reflected += o.reflected, refracted += o.refracted;
    shadowSkipped += o.shadowSkipped, shadowInferred += o.shadowInferred;
    trace.nodeVisits += o.trace.nodeVisits;
    trace.primitiveTests += o.trace.primitiveTests;
    return *this;
}

Shader::Shader(const fb::SceneFile& file, const fb::Scene& scene, const fb::Job& job,
               const LightSampling& lightSampling, const ShaderOptions& options)
    : geometry_(scene), width_(job.width()), height_(job.height()), lightSampling_(lightSampling),
      quick_(job.quick()), shortcuts_(options.shortcuts) {
    if (scene.surfaces())
        for (const fb::Surface* s : *scene.surfaces()) surfaces_.push_back(unpack(file, *s));
    // A surface blocks light for certain unless rsc found that something can let light through
    // it (lib/lower). Without the shortcuts, any brush or texture is taken to be able to.
    for (size_t i = 0; i < surfaces_.size(); ++i) {
        const fb::Surface& fs = *scene.surfaces()->Get(static_cast<flatbuffers::uoffset_t>(i));
        const Surface& s = surfaces_[i];
        bool opaque =
            !fs.transmits() && (options.shortcuts || (s.brushes.empty() && s.textures.empty()));
        opaque_.push_back(opaque ? 1 : 0);
        anyTransparent_ = anyTransparent_ || !opaque;
    }
    if (scene.lights())
        for (auto it = scene.lights()->rbegin(); it != scene.lights()->rend(); ++it)
            lights_.push_back(unpack(**it));
    if (scene.actors())
        for (const fb::Actor* a : *scene.actors()) {
            auto track = [](const flatbuffers::Vector<const fb::Keyframe*>* keys) {
                std::vector<Key> out;
                if (keys)
                    for (const fb::Keyframe* k : *keys)
                        out.push_back(
                            {k->from(), k->to(), glm::dvec3(toGlm(k->value())), k->spline()});
                return out;
            };
            actors_.push_back({track(a->position()), track(a->alignment()), track(a->size())});
        }
    const fb::World& w = *job.world();
    world_ = World{toGlm(*w.background()),
                   toGlm(*w.ambient()),
                   w.fog_length(),
                   w.fog_height(),
                   toGlm(*w.fog_color()),
                   pictureView(file, w.backdrop()),
                   pictureView(file, w.reflection_map())};
}

Color Shader::primary(const Ray& ray, PixelPosition pixel, RayCounts& counts,
                      const ScenePose* pose) const {
    ++counts.primary;
    pixel.key = pixelKey(lightSampling_.seed, pixel.column, pixel.row);
    return trace(ray, Path{1, Color(1.0f), false, pixel, pose}, PrimitiveId{}, RayKind::Primary,
                 counts, nullptr);
}

void Shader::poseAt(double t, ScenePose& pose) const {
    pose.actors.resize(actors_.size());
    for (size_t i = 0; i < actors_.size(); ++i) {
        ActorMotion m = actorMotion(actors_[i].position, actors_[i].alignment, actors_[i].size, t);
        ActorPose& p = pose.actors[i];
        p.linear = glm::mat3(m.linear);
        p.inverse = glm::mat3(glm::inverse(m.linear));
        p.rotation = glm::mat3(m.rotation);
        p.translation = glm::vec3(m.translation);
        p.scale = glm::vec3(m.scale);
    }
}

Light Shader::lightAt(const Light& light, const ScenePose* pose) const {
    if (!pose || (light.actor < 0 && light.lookActor < 0)) return light;
    Light l = light;
    if (const ActorPose* a = pose->of(light.actor)) {
        l.position = a->toWorld(light.position);
        l.direction = a->rotation * light.direction;
        l.size = light.size * a->scale.x; // as the original: the radius follows size.x
    }
    if (const ActorPose* look = pose->of(light.lookActor))
        l.lookpoint = look->toWorld(light.lookpoint);
    else if (const ActorPose* moved = pose->of(light.actor))
        l.lookpoint = moved->toWorld(light.lookpoint);
    glm::vec3 axis = l.lookpoint - l.position;
    float len = glm::length(axis);
    if (len > 0.0f) l.spotAxis = axis / len;
    return l;
}

Color Shader::backdropAt(PixelPosition pixel) const {
    const texture::BrushImageView& b = world_.backdrop;
    if (!b.pixels) return Color(0.0f);
    texture::PixelPosition at{static_cast<unsigned>(uint64_t{pixel.column} * b.width / width_),
                              static_cast<unsigned>(uint64_t{pixel.row} * b.height / height_), 0.0,
                              0.0};
    return texture::sampleBrush(b, at, false);
}

// The latitude-longitude map of docs/shading.md, "Reflection map": +y is the top row, the seam
// on +x, bilinear with wrap-around.
Color Shader::environment(const glm::vec3& d) const {
    const texture::BrushImageView& m = world_.reflectionMap;
    if (!m.pixels) return world_.background;
    double v = std::acos(std::clamp(double(d.y), -1.0, 1.0)) / M_PI;
    double u = 0.0;
    double ring = std::sin(M_PI * v);
    if (ring > 1e-9) {
        double t = std::acos(std::clamp(double(d.x) / ring, -1.0, 1.0)) / (2.0 * M_PI);
        u = d.z > 0.0f ? 1.0 - t : t;
    }
    double x = u * m.width, y = v * m.height;
    double fx = std::floor(x), fy = std::floor(y);
    auto wrap = [](double c, unsigned n) {
        long i = static_cast<long>(c) % static_cast<long>(n);
        return static_cast<unsigned>(i < 0 ? i + n : i);
    };
    texture::PixelPosition at{wrap(fx, m.width), wrap(fy, m.height), x - fx, y - fy};
    return texture::sampleBrush(m, at, true);
}

Material Shader::materialAt(uint32_t surface, const glm::vec3& point, glm::vec3& normal,
                            const ScenePose* pose) const {
    const Surface& s = surfaces_[surface];
    Material m = s.material;
    if (s.brushes.empty() && s.textures.empty()) return m;
    texture::Patch patch{normal, m.diffuse, m.reflect, m.transpar, m.specular, m.difftrans};
    // A brush or texture bound to an actor is looked up where the point was at time 0, so it
    // moves with the actor like everything else.
    auto inFrameOf = [&](int32_t actor, auto&& apply) {
        const ActorPose* a = pose ? pose->of(actor) : nullptr;
        if (!a) return apply(point);
        patch.normal = a->normalToLocal(patch.normal);
        apply(a->toLocal(point));
        patch.normal = a->normalToWorld(patch.normal);
    };
    for (const SurfaceBrush& b : s.brushes)
        inFrameOf(b.actor,
                  [&](const glm::vec3& p) { texture::applyBrush(b.mapping, b.image, p, patch); });
    for (const SurfaceTexture& t : s.textures)
        inFrameOf(t.actor, [&](const glm::vec3& p) {
            texture::apply(t.kind, t.parameters, t.axes, p, patch);
        });
    m.diffuse = patch.diffuse, m.reflect = patch.reflect, m.transpar = patch.transpar;
    m.specular = patch.specular, m.difftrans = patch.difftrans;
    normal = patch.normal;
    return m;
}

Color Shader::fogHit(const Ray& ray, float distance, const Color& c) const {
    if (!(world_.fogLength > kZero)) return c;
    float inFog = lengthInFog(ray, distance, world_.fogHeight);
    if (!(inFog > kZero)) return c;
    float exponent = std::log(0.5f) * inFog / world_.fogLength;
    float f = exponent < -10.0f ? 0.0f : std::exp(exponent);
    return f * c + (1.0f - f) * world_.fogColor;
}

Color Shader::fogMiss(const Ray& ray, const Color& c) const {
    return fogHit(ray, kInfinity, c);
}

Color Shader::trace(const Ray& ray, const Path& path, PrimitiveId exclude, RayKind kind,
                    RayCounts& counts, float* distance) const {
    Hit hit;
    if (!geometry_.intersect(ray, 0.0f, kInfinity, exclude, hit, counts.trace, path.pose)) {
        if (distance) *distance = kInfinity;
        // Primary and refracted rays see the backdrop behind the pixel, undistorted, as the
        // original did; reflections see the reflection map.
        Color behind = kind == RayKind::Reflected ? environment(ray.direction)
                       : world_.backdrop.pixels   ? backdropAt(path.pixel)
                                                  : world_.background;
        return fogMiss(ray, behind);
    }
    if (distance) *distance = hit.t;
    return fogHit(ray, hit.t, shade(ray, hit, path, counts));
}

Color Shader::transmitted(const glm::vec3& from, const glm::vec3& toLight, float distance,
                          PrimitiveId exclude, Color light, RayCounts& counts,
                          const ScenePose* pose, const ShadowSubset* subset) const {
    Ray ray{from, toLight};
    float tMin = 0.0f;
    // Any opaque blocker ends it, and the octree can stop at the first one it meets; a segment
    // that met nothing at all lets the light through unfiltered.
    ++counts.shadow;
    Occlusion met =
        geometry_.occluded(ray, tMin, distance, exclude, opaque_, counts.trace, pose, subset);
    if (met == Occlusion::Blocked) return Color(0.0f);
    if (met == Occlusion::Clear) return light;
    // Each transparent surface on the way filters the light (a transparent sphere filters
    // it twice, once per crossing).
    while (true) {
        ++counts.shadow;
        Hit hit;
        if (!geometry_.intersect(ray, tMin, distance, exclude, hit, counts.trace, pose, subset))
            return light;
        SurfacePoint sp = geometry_.surfacePoint(ray, hit, pose);
        glm::vec3 normal = sp.shadingNormal; // only textures that bend it look at it here
        const Color filter = materialAt(sp.surface, sp.position, normal, pose).transpar;
        if (!anyAbove(filter, kZero)) return Color(0.0f);
        light *= filter;
        if (!anyAbove(light, kZero)) return Color(0.0f);
        tMin = hit.t + spawnOffset(sp); // past this crossing, not past the next
    }
}

// DISTRIB SOFTSHADOW ... ADAPTIVE: the grid splits in four blocks (sharing its middle row and
// column), and each block's corner cells are traced; where all four let through the same light,
// the cells inside are taken to as well, and where they differ the block splits again, down to
// blocks of 2×2, which are traced whole. The sum runs over the cells in grid order as the fixed
// grid's does, so where every cell is traced the result is the grid's.
template <class Aim, class Shadow>
Color Shader::adaptiveArea(uint32_t side, Aim&& aim, Shadow&& shadow, bool uniform, Color colour,
                           RayCounts& counts) const {
    constexpr uint32_t kMaxCells = 64;
    // The whole grid's four corners lie on the disk's rim and miss a blocker before its middle,
    // so the first split is always made: the corners, edge middles and centre come first.
    constexpr int kFirstLevel = 1;
    using SampleType = decltype(aim(0u));
    std::array<SampleType, kMaxCells> aimed{};
    std::array<Color, kMaxCells> through{};
    std::array<uint8_t, kMaxCells> known{}; // 0: not yet, 1: traced, 2: taken from its block
    const uint32_t samples = side * side;
    // Without fall-off and away from the light every cell brings `colour`, so only the traced
    // ones need their point on the disk.
    std::array<uint8_t, kMaxCells> aimedYet{};
    auto sampleOf = [&](uint32_t k) -> const SampleType& {
        if (!aimedYet[k]) aimed[k] = aim(k), aimedYet[k] = 1;
        return aimed[k];
    };
    auto trace = [&](uint32_t k) {
        if (known[k] == 1) return;
        const SampleType& sm = sampleOf(k);
        through[k] = sm.lit ? shadow(sm, Color(1.0f)) : Color(0.0f);
        known[k] = 1;
    };
    auto block = [&](auto&& self, uint32_t i0, uint32_t i1, uint32_t j0, uint32_t j1,
                     int level) -> void {
        if (i1 - i0 <= 1 && j1 - j0 <= 1) {
            for (uint32_t j = j0; j <= j1; ++j)
                for (uint32_t i = i0; i <= i1; ++i) trace(j * side + i);
            return;
        }
        const uint32_t corners[4] = {j0 * side + i0, j0 * side + i1, j1 * side + i0,
                                     j1 * side + i1};
        bool agree = true;
        for (uint32_t c : corners) {
            trace(c);
            agree = agree && sampleOf(c).lit && through[c] == through[corners[0]];
        }
        if (agree && level >= kFirstLevel) {
            for (uint32_t j = j0; j <= j1; ++j)
                for (uint32_t i = i0; i <= i1; ++i)
                    if (known[j * side + i] != 1) {
                        through[j * side + i] = through[corners[0]];
                        known[j * side + i] = 2;
                    }
            return;
        }
        uint32_t im = i1 - i0 > 1 ? (i0 + i1) / 2 : i1, jm = j1 - j0 > 1 ? (j0 + j1) / 2 : j1;
        for (auto [a0, a1] : {std::pair{i0, im}, std::pair{im, i1}}) {
            if (a0 == a1 && im == i1 && a0 != i0) continue; // not split along i
            for (auto [b0, b1] : {std::pair{j0, jm}, std::pair{jm, j1}}) {
                if (b0 == b1 && jm == j1 && b0 != j0) continue;
                self(self, a0, a1, b0, b1, level + 1);
            }
        }
    };
    block(block, 0, side - 1, 0, side - 1, 0);
    Color sum(0.0f);
    for (uint32_t k = 0; k < samples; ++k) {
        if (known[k] == 2) ++counts.shadowInferred;
        if (uniform && known[k] == 2) {
            sum += colour * through[k];
            continue;
        }
        const SampleType& sm = sampleOf(k);
        if (sm.lit) sum += sm.light * through[k];
    }
    return sum / static_cast<float>(samples);
}

Color Shader::lightReaching(const Light& light, uint32_t lightIndex, const glm::vec3& h,
                            const glm::vec3& g, const glm::vec3& t, Color colour, bool shadowed,
                            float offset, PrimitiveId self, const Path& path,
                            RayCounts& counts) const {
    const LightSampling& ls = lightSampling_;
    const PixelPosition& pixel = path.pixel;
    // A light with a size casts soft shadows: its disk, facing the hit point, is sampled on a
    // stratified side×side grid (the intended grid; the original's collapsed to one row).
    uint32_t side = ls.referenceSide > 0 ? 1 : ls.side;
    bool area = shadowed && light.size > 0.0f && (side > 1 || ls.referenceSide > 0);
    uint32_t samples = area ? side * side : 1;
    glm::vec3 u(0.0f), v(0.0f);
    if (area) {
        // Two unit vectors perpendicular to the light-to-hit direction.
        glm::vec3 helper = std::abs(t.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
        u = glm::normalize(glm::cross(t, helper));
        v = glm::cross(t, u);
    }
    // The many shadow rays towards one disk can meet only what lies in the cone from here to
    // it; found once, that is often nothing, or one sphere of the scene. Every ray starts
    // within `offset` of h on either side.
    ShadowSubset subset;
    const ShadowSubset* reach = nullptr;
    bool nowhereNear = false; // no point of the disk can be where h is
    if (area && samples > 1) {
        glm::dvec3 toLight = glm::dvec3(light.position) - glm::dvec3(h);
        nowhereNear =
            glm::length(toLight) > 1.001 * double(light.size) + 1e-5 * glm::length(toLight);
        if (shortcuts_) {
            geometry_.shadowSubset(h, 2.0f * offset, light.position, light.size, self, path.pose,
                                   subset);
            reach = &subset;
            // Nothing in reach and no fall-off: every sample brings the whole colour.
            if (subset.empty() && !(light.falloff > kZero) && nowhereNear) {
                counts.shadowSkipped += samples;
                Color sum(0.0f);
                for (uint32_t k = 0; k < samples; ++k) sum += colour;
                return sum / static_cast<float>(samples);
            }
        }
    }
    // Sample k: where on the disk it aims, and the light it brings before shadows (none when it
    // is beyond the fall-off or where h is).
    struct Sample {
        glm::vec3 fromLight{0.0f};
        float dist = 0.0f;
        Color light{0.0f};
        bool lit = false;
    };
    auto aim = [&](uint32_t k) {
        Sample sm;
        glm::vec3 position = light.position;
        if (area) {
            uint32_t n = side, cell = k;
            if (ls.referenceSide > 0) {
                n = ls.referenceSide;
                cell = shuffledCell(pixel.sample, n * n, ls.seed, pixel.column, pixel.row,
                                    SampleUse::LightCell);
            }
            bool jitter = ls.jitter || ls.referenceSide > 0;
            float a =
                jitter ? random01(pixel.key, pixel.sample * 64 + k, lightIndex, SampleUse::LightX)
                       : 0.5f;
            float b =
                jitter ? random01(pixel.key, pixel.sample * 64 + k, lightIndex, SampleUse::LightY)
                       : 0.5f;
            glm::vec2 q = diskPoint(cell % n, cell / n, n, a, b);
            position += light.size * (q.x * u + q.y * v);
        }
        sm.fromLight = h - position;
        sm.dist = glm::length(sm.fromLight);
        if (!(sm.dist > 0.0f)) return sm;
        sm.light = colour;
        if (light.falloff > kZero) {
            float f = 1.0f - sm.dist / light.falloff;
            if (f <= 0.0f) return sm;
            sm.light *= f;
        }
        sm.lit = true;
        return sm;
    };
    // What of `lc` gets through from the sample's point to h.
    auto shadow = [&](const Sample& sm, Color lc) {
        if (reach && reach->empty()) {
            ++counts.shadowSkipped;
            return lc;
        }
        glm::vec3 toLight = -sm.fromLight / sm.dist;
        glm::vec3 faces = glm::dot(toLight, g) >= 0.0f ? g : -g;
        return transmitted(h + offset * faces, toLight, sm.dist, self, lc, counts, path.pose,
                           reach);
    };
    if (area && ls.adaptive && side > 3) // up to 3×3 the first split traces every cell
        return adaptiveArea(side, aim, shadow, nowhereNear && !(light.falloff > kZero), colour,
                            counts);
    Color sum(0.0f);
    for (uint32_t k = 0; k < samples; ++k) {
        Sample sm = aim(k);
        if (!sm.lit) continue;
        sum += shadowed ? shadow(sm, sm.light) : sm.light;
    }
    return sum / static_cast<float>(samples);
}

Color Shader::shade(const Ray& ray, const Hit& hit, const Path& path, RayCounts& counts) const {
    HitFrame f;
    f.point = geometry_.surfacePoint(ray, hit, path.pose);
    f.self = hit.primitive;
    f.d = ray.direction;
    f.h = f.point.position;
    // Surfaces are two-sided: both normals face the incoming ray.
    f.g = f.point.geometricNormal, f.n = f.point.shadingNormal;
    if (glm::dot(f.d, f.g) > 0.0f) f.g = -f.g;
    if (glm::dot(f.d, f.n) > 0.0f) f.n = -f.n;
    f.s = materialAt(f.point.surface, f.h, f.n, path.pose);
    f.k = -glm::dot(f.d, f.n);
    f.r = f.d + 2.0f * f.k * f.n;
    // A Phong normal can mirror the ray below the geometric surface; lift it just above.
    float rg = glm::dot(f.r, f.g);
    if (rg < tolerance::kReflectionLift) {
        f.k += (tolerance::kReflectionLift - rg) /
               (2.0f * std::max(glm::dot(f.n, f.g), tolerance::kReflectionLift));
        f.r = glm::normalize(f.d + 2.0f * f.k * f.n);
    }
    f.offset = spawnOffset(f.point);

    Color c = f.s.ambient * world_.ambient;
    for (uint32_t lightIndex = 0; lightIndex < lights_.size(); ++lightIndex)
        direct(f, lightIndex, path, counts, c);
    if (quick_) {
        if (anyAbove(f.s.reflect, kZero))
            c += f.s.reflect * fogMiss(Ray{f.h, f.r}, environment(f.r));
        return c;
    }
    if (path.depth >= kMaxDepth) return c;
    if (anyAbove(f.s.transpar, kZero)) c = refracted(f, c, path, counts);
    if (anyAbove(f.s.reflect, kZero)) c += reflected(f, path, counts);
    return c;
}

void Shader::direct(const HitFrame& f, uint32_t lightIndex, const Path& path, RayCounts& counts,
                    Color& c) const {
    const Material& s = f.s;
    const Light light = lightAt(lights_[lightIndex], path.pose);
    glm::vec3 fromLight = f.h - light.position;
    float dist = glm::length(fromLight);
    if (!(dist > 0.0f)) return;
    glm::vec3 t = fromLight / dist;
    glm::vec3 ld = light.kind == fb::LightKind::Directional ? light.direction : t;
    Color lc = light.color;
    if (light.kind == fb::LightKind::Spot) {
        float cosine = glm::dot(t, light.spotAxis);
        if (cosine < light.cosAngle) return;
        if (light.falloffRadius < 1.0f) {
            if (light.cosAngle >= 1.0f) return;
            // 0 on the axis, 1 at the cone's edge, in cosine space as the original.
            float edge = (1.0f - cosine) / (1.0f - light.cosAngle);
            if (edge > light.falloffRadius) {
                float sm = (edge - 1.0f) / (light.falloffRadius - 1.0f);
                lc *= sm * sm * (3.0f - 2.0f * sm);
            }
        }
    } else if (light.kind == fb::LightKind::Directional) {
        if (glm::dot(t, light.direction) <= 0.0f) return;
    }
    // A light behind the surface adds nothing unless the surface is translucent: it needs no
    // shadow rays.
    float cosine = s.bright ? 1.0f : -glm::dot(ld, f.n);
    if (!(cosine > 0.0f) && !(s.transluc > kZero)) return;
    bool shadowed = light.shadow && !quick_ && !s.bright;
    lc =
        lightReaching(light, lightIndex, f.h, f.g, t, lc, shadowed, f.offset, f.self, path, counts);
    if (!anyAbove(lc, kZero)) return;
    // Added to c term by term, in the order RayStorm adds them (the sums round alike).
    if (cosine > 0.0f) {
        c += cosine * lc * s.diffuse;
        if (s.refexp > kZero) {
            float sc = -glm::dot(f.r, ld);
            if (sc > kZero) c += std::pow(sc, s.refexp) * lc * s.specular;
        }
        return;
    }
    // Light from behind shows through. The original multiplied the whole colour gathered so far
    // by TRANSLUC; we scale this light's share (docs/compatibility.md).
    Color through = -cosine * lc * s.difftrans;
    if (s.transexp > kZero) {
        float sc = glm::dot(f.r, ld);
        if (sc > kZero) through += std::pow(sc, s.transexp) * lc * s.spectrans;
    }
    c += s.transluc * through;
}

Color Shader::refracted(const HitFrame& f, Color c, const Path& path, RayCounts& counts) const {
    const Material& s = f.s;
    Color next = s.transpar * path.contribution;
    if (!anyAbove(next, kContributionCutoff)) return c;
    // Whether the ray is inside follows the path (it flips at every refraction), so an open slab
    // of two planes refracts in and out like a closed solid.
    float eta = path.inside ? s.refrindex : 1.0f / s.refrindex;
    float c2 = 1.0f - eta * eta * (1.0f - f.k * f.k);
    // Total internal reflection: the original adds nothing from this branch.
    if (c2 < 0.0f) return c;
    glm::vec3 dir = glm::normalize(eta * f.d + (eta * f.k - std::sqrt(c2)) * f.n);
    glm::vec3 side = glm::dot(dir, f.g) >= 0.0f ? f.g : -f.g;
    Ray ray{f.h + f.offset * side, dir};
    ++counts.refracted;
    float lambda;
    Color ct = trace(ray, Path{path.depth + 1, next, !path.inside, path.pixel, path.pose},
                     PrimitiveId{}, RayKind::Refracted, counts, &lambda);
    if (lambda < kInfinity && s.foglen > kZero) {
        float fog = std::pow(0.5f, lambda / s.foglen);
        ct = fog * ct + (1.0f - fog) * s.transpar;
    } else {
        ct *= s.transpar;
    }
    return c * (Color(1.0f) - s.transpar) + ct;
}

Color Shader::reflected(const HitFrame& f, const Path& path, RayCounts& counts) const {
    Color next = f.s.reflect * path.contribution;
    if (!anyAbove(next, kContributionCutoff)) return Color(0.0f);
    ++counts.reflected;
    Ray ray{f.h + f.offset * f.g, f.r};
    return f.s.reflect * trace(ray, Path{path.depth + 1, next, path.inside, path.pixel, path.pose},
                               f.self, RayKind::Reflected, counts, nullptr);
}

void toBytes(const Color& color, uint8_t out[3]) {
    float v[3] = {color.r * 255.0f, color.g * 255.0f, color.b * 255.0f};
    for (int i = 0; i < 3; ++i) {
        if (v[i] > 255.0f) {
            float f = 255.0f / v[i];
            for (float& x : v) x *= f;
            v[i] = 255.0f;
        }
    }
    for (int i = 0; i < 3; ++i) {
        float x = v[i];
        out[i] = x <= 0.0f || !(x == x) ? 0 : x >= 255.0f ? 255 : static_cast<uint8_t>(x);
    }
}

} // namespace rs::render
