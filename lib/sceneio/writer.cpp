#include "sceneio/geometry_io.h"
#include "sceneio/scene_file.h"
#include "schema/vocabulary.h"

#include <algorithm>
#include <glm/common.hpp>

namespace rs::sceneio {

namespace {

// The file's enums are the texture library's, value for value.
static_assert(static_cast<int>(fb::TextureKind::Hurricane) ==
              static_cast<int>(texture::Kind::Hurricane));
static_assert(static_cast<int>(fb::TextureKind::Bump) == static_cast<int>(texture::Kind::Bump));
static_assert(static_cast<int>(fb::BrushType::Specular) ==
              static_cast<int>(texture::BrushType::Specular));
static_assert(static_cast<int>(fb::BrushType::Filter) ==
              static_cast<int>(texture::BrushType::Filter));
static_assert(static_cast<int>(fb::BrushWrap::WrapXY) ==
              static_cast<int>(texture::BrushWrap::WrapXY));
static_assert(static_cast<int>(fb::BrushWrap::WrapX) ==
              static_cast<int>(texture::BrushWrap::WrapX));

using detail::toFb;
using detail::writeGroup;

int32_t actorIndex(const std::optional<uint32_t>& actor) {
    return actor ? static_cast<int32_t>(*actor) : -1;
}

flatbuffers::Offset<fb::Axes> writeAxes(flatbuffers::FlatBufferBuilder& fbb,
                                        const texture::TextureAxes& a) {
    fb::Vec3 pos = toFb(a.pos), x = toFb(a.x), y = toFb(a.y), z = toFb(a.z), size = toFb(a.size);
    return fb::CreateAxes(fbb, &pos, &x, &y, &z, &size);
}

flatbuffers::Offset<fb::Scene> writeScene(flatbuffers::FlatBufferBuilder& fbb,
                                          const lower::Scene& lowered) {
    const scene::Scene& s = *lowered.model;
    std::vector<flatbuffers::Offset<fb::Surface>> surfaces;
    for (size_t i = 0; i < s.surfaces.size(); ++i) {
        const scene::Surface& sf = s.surfaces[i];
        const lower::SurfaceTraits& traits = lowered.surfaces[i];
        std::vector<flatbuffers::Offset<fb::Brush>> brushes;
        for (const scene::Brush& b : sf.brushes) {
            const texture::Brush& m = b.mapping;
            brushes.push_back(fb::CreateBrush(fbb, b.picture, static_cast<fb::BrushType>(m.type),
                                              static_cast<fb::BrushWrap>(m.wrap), m.repeat,
                                              m.mirror, m.soft, writeAxes(fbb, m.axes),
                                              actorIndex(b.actor)));
        }
        std::vector<flatbuffers::Offset<fb::Texture>> textures;
        for (const scene::Texture& t : sf.textures)
            textures.push_back(
                fb::CreateTexture(fbb, static_cast<fb::TextureKind>(t.kind),
                                  fbb.CreateVector(t.parameters.data(), t.parameters.size()),
                                  writeAxes(fbb, t.axes), actorIndex(t.actor)));
        auto name = fbb.CreateString(sf.name);
        auto brushVector = fbb.CreateVector(brushes);
        auto textureVector = fbb.CreateVector(textures);
        fb::SurfaceBuilder out(fbb);
        out.add_name(name);
        // Every attribute of the vocabulary, under its own name (schema/vocabulary.h).
#define RS_WRITE_COLOUR(member, keyword, value)                                                    \
    fb::Vec3 member = toFb(sf.member);                                                             \
    out.add_##member(&member);
        RS_SURFACE_COLOURS(RS_WRITE_COLOUR)
#undef RS_WRITE_COLOUR
#define RS_WRITE_VALUE(member, ...) out.add_##member(sf.member);
        RS_SURFACE_NUMBERS(RS_WRITE_VALUE)
        RS_SURFACE_SWITCHES(RS_WRITE_VALUE)
#undef RS_WRITE_VALUE
        out.add_brushes(brushVector);
        out.add_textures(textureVector);
        out.add_transmits(traits.transmits);
        out.add_bends_normal(traits.bendsNormal);
        surfaces.push_back(out.Finish());
    }
    std::vector<flatbuffers::Offset<fb::Light>> lights;
    for (const scene::Light& l : s.lights) {
        fb::Vec3 pos = toFb(l.position), color = toFb(l.color), look = toFb(l.lookpoint),
                 dir = toFb(l.direction);
        fb::LightKind kind = l.kind == scene::LightKind::Point  ? fb::LightKind::Point
                             : l.kind == scene::LightKind::Spot ? fb::LightKind::Spot
                                                                : fb::LightKind::Directional;
        lights.push_back(fb::CreateLight(fbb, kind, &pos, &color, l.size, l.shadow, l.falloff,
                                         &look, l.cosAngle, l.falloffRadius, &dir,
                                         actorIndex(l.actor), actorIndex(l.lookActor)));
    }
    std::vector<fb::Plane> planes;
    for (const scene::Plane& p : s.planes)
        planes.emplace_back(toFb(p.point), toFb(p.normal), p.surface);
    std::vector<flatbuffers::Offset<fb::Group>> groups;
    for (const lower::Group& g : lowered.groups) groups.push_back(writeGroup(fbb, g));
    auto keys = [&](const std::vector<scene::Keyframe>& track) {
        std::vector<fb::Keyframe> out;
        for (const scene::Keyframe& k : track)
            out.emplace_back(k.from, k.to, toFb(k.value), k.spline);
        return fbb.CreateVectorOfStructs(out);
    };
    std::vector<flatbuffers::Offset<fb::Actor>> actors;
    for (const scene::Actor& a : s.actors)
        actors.push_back(fb::CreateActor(fbb, fbb.CreateString(a.name), keys(a.position),
                                         keys(a.alignment), keys(a.size)));
    std::vector<int32_t> planeActors;
    bool anyPlaneActor = std::any_of(s.planes.begin(), s.planes.end(),
                                     [](const scene::Plane& p) { return p.actor.has_value(); });
    if (anyPlaneActor)
        for (const scene::Plane& p : s.planes) planeActors.push_back(actorIndex(p.actor));
    return fb::CreateScene(fbb, fbb.CreateVector(surfaces), fbb.CreateVector(lights),
                           fbb.CreateVectorOfStructs(planes), fbb.CreateVector(groups),
                           s.octreeDepth, s.minObjects, fbb.CreateVector(actors),
                           fbb.CreateVector(planeActors));
}

fb::PictureFormat toFb(ImageFormat f) {
    switch (f) {
    case ImageFormat::Ilbm:
        return fb::PictureFormat::Ilbm;
    case ImageFormat::Png:
        return fb::PictureFormat::Png;
    case ImageFormat::Tga:
        return fb::PictureFormat::Tga;
    case ImageFormat::Jpeg:
        return fb::PictureFormat::Jpeg;
    }
    return fb::PictureFormat::Ilbm;
}

flatbuffers::Offset<fb::Job> writeJob(flatbuffers::FlatBufferBuilder& fbb, const scene::Job& j) {
    fb::Vec3 pos = toFb(j.camera.position), view = toFb(j.camera.viewpoint),
             up = toFb(j.camera.viewup);
    auto camera = fb::CreateCamera(
        fbb, &pos, &view, &up, j.camera.fovX, j.camera.fovY, j.camera.focalDistance,
        j.camera.aperture, actorIndex(j.camera.positionActor), actorIndex(j.camera.viewActor));
    fb::Vec3 back = toFb(j.world.background), ambient = toFb(j.world.ambient),
             fog = toFb(j.world.fogColor);
    auto picture = [](const std::optional<uint32_t>& p) {
        return p ? static_cast<int32_t>(*p) : -1;
    };
    auto world = fb::CreateWorld(fbb, &back, &ambient, j.world.randomJitter, j.world.fogLength,
                                 j.world.fogHeight, &fog, picture(j.world.backdrop),
                                 picture(j.world.reflectionMap));
    fb::Vec3 contrast = toFb(j.antialias.contrast);
    auto antialias =
        fb::CreateAntialias(fbb, j.antialias.samples, j.antialias.filterWidth, &contrast);
    std::vector<flatbuffers::Offset<fb::Output>> outputs;
    for (const scene::Output& o : j.outputs)
        outputs.push_back(fb::CreateOutput(fbb, fbb.CreateString(o.name), toFb(o.format)));
    return fb::CreateJob(fbb, j.scene, j.width, j.height, camera, world, antialias,
                         j.distribSamples, j.distribSoftShadow, j.quick, j.timeFrom, j.timeTo,
                         j.left, j.top, j.right, j.bottom, j.hyperstep, fbb.CreateVector(outputs),
                         j.sourceLine, j.adaptiveSoftShadow);
}

} // namespace

std::vector<uint8_t> writeSceneFile(const lower::Program& lowered, const std::string& generator) {
    const scene::Program& program = *lowered.model;
    flatbuffers::FlatBufferBuilder fbb(1 << 16);
    std::vector<flatbuffers::Offset<fb::Scene>> scenes;
    for (const lower::Scene& s : lowered.scenes) scenes.push_back(writeScene(fbb, s));
    std::vector<flatbuffers::Offset<fb::Job>> jobs;
    for (const scene::Job& j : program.jobs) jobs.push_back(writeJob(fbb, j));
    std::vector<flatbuffers::Offset<fb::Picture>> pictures;
    for (const scene::Picture& p : program.pictures)
        pictures.push_back(fb::CreatePicture(fbb, fbb.CreateString(p.path), p.width, p.height,
                                             p.channels, fbb.CreateVector(p.pixels)));
    auto root = fb::CreateSceneFile(fbb, kFormatVersion, fbb.CreateString(generator),
                                    fbb.CreateString(program.source), fbb.CreateVector(scenes),
                                    fbb.CreateVector(jobs), fbb.CreateVector(pictures));
    fb::FinishSceneFileBuffer(fbb, root);
    return std::vector<uint8_t>(fbb.GetBufferPointer(), fbb.GetBufferPointer() + fbb.GetSize());
}

} // namespace rs::sceneio
