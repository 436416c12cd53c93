#include <algorithm>

#include <glm/common.hpp>

#include "sceneio/geometry_io.h"
#include "sceneio/scene_file.h"

namespace rs::sceneio {

namespace {

using detail::toFb;
using detail::writeGroup;

flatbuffers::Offset<fb::Scene> writeScene(flatbuffers::FlatBufferBuilder& fbb, const scene::Scene& s) {
    std::vector<flatbuffers::Offset<fb::Surface>> surfaces;
    for (const scene::Surface& sf : s.surfaces) {
        fb::Vec3 ambient = toFb(sf.ambient), diffuse = toFb(sf.diffuse), specular = toFb(sf.specular),
                 difftrans = toFb(sf.difftrans), spectrans = toFb(sf.spectrans),
                 reflect = toFb(sf.reflect), transpar = toFb(sf.transpar);
        surfaces.push_back(fb::CreateSurface(fbb, fbb.CreateString(sf.name), &ambient, &diffuse,
                                             &specular, &difftrans, &spectrans, &reflect, &transpar,
                                             sf.refexp, sf.transexp, sf.transluc, sf.refrindex,
                                             sf.foglen, sf.bright));
    }
    std::vector<flatbuffers::Offset<fb::Light>> lights;
    for (const scene::Light& l : s.lights) {
        fb::Vec3 pos = toFb(l.position), color = toFb(l.color), look = toFb(l.lookpoint),
                 dir = toFb(l.direction);
        fb::LightKind kind = l.kind == scene::LightKind::Point ? fb::LightKind::Point
                             : l.kind == scene::LightKind::Spot ? fb::LightKind::Spot
                                                                : fb::LightKind::Directional;
        lights.push_back(fb::CreateLight(fbb, kind, &pos, &color, l.size, l.shadow, l.falloff, &look,
                                         l.cosAngle, l.falloffRadius, &dir));
    }
    std::vector<fb::Plane> planes;
    for (const scene::Plane& p : s.planes) planes.emplace_back(toFb(p.point), toFb(p.normal), p.surface);
    std::vector<flatbuffers::Offset<fb::Group>> groups{writeGroup(fbb, s.group, s)};
    return fb::CreateScene(fbb, fbb.CreateVector(surfaces), fbb.CreateVector(lights),
                           fbb.CreateVectorOfStructs(planes), fbb.CreateVector(groups), s.octreeDepth,
                           s.minObjects);
}

fb::PictureFormat toFb(scene::PictureFormat f) {
    switch (f) {
    case scene::PictureFormat::Ilbm: return fb::PictureFormat::Ilbm;
    case scene::PictureFormat::Png: return fb::PictureFormat::Png;
    case scene::PictureFormat::Tga: return fb::PictureFormat::Tga;
    case scene::PictureFormat::Jpeg: return fb::PictureFormat::Jpeg;
    }
    return fb::PictureFormat::Ilbm;
}

flatbuffers::Offset<fb::Job> writeJob(flatbuffers::FlatBufferBuilder& fbb, const scene::Job& j) {
    fb::Vec3 pos = toFb(j.camera.position), view = toFb(j.camera.viewpoint), up = toFb(j.camera.viewup);
    auto camera = fb::CreateCamera(fbb, &pos, &view, &up, j.camera.fovX, j.camera.fovY,
                                   j.camera.focalDistance, j.camera.aperture);
    fb::Vec3 back = toFb(j.world.background), ambient = toFb(j.world.ambient),
             fog = toFb(j.world.fogColor);
    auto world = fb::CreateWorld(fbb, &back, &ambient, j.world.randomJitter, j.world.fogLength,
                                 j.world.fogHeight, &fog);
    fb::Vec3 contrast = toFb(j.antialias.contrast);
    auto antialias = fb::CreateAntialias(fbb, j.antialias.samples, j.antialias.filterWidth, &contrast);
    std::vector<flatbuffers::Offset<fb::Output>> outputs;
    for (const scene::Output& o : j.outputs)
        outputs.push_back(fb::CreateOutput(fbb, fbb.CreateString(o.name), toFb(o.format)));
    return fb::CreateJob(fbb, j.scene, j.width, j.height, camera, world, antialias, j.distribSamples,
                         j.distribSoftShadow, j.quick, j.timeFrom, j.timeTo, j.left, j.top, j.right,
                         j.bottom, j.hyperstep, fbb.CreateVector(outputs), j.sourceLine);
}

} // namespace

std::vector<uint8_t> writeSceneFile(const scene::Program& program, const std::string& generator) {
    flatbuffers::FlatBufferBuilder fbb(1 << 16);
    std::vector<flatbuffers::Offset<fb::Scene>> scenes;
    for (const scene::Scene& s : program.scenes) scenes.push_back(writeScene(fbb, s));
    std::vector<flatbuffers::Offset<fb::Job>> jobs;
    for (const scene::Job& j : program.jobs) jobs.push_back(writeJob(fbb, j));
    auto root = fb::CreateSceneFile(fbb, kFormatVersion, fbb.CreateString(generator),
                                    fbb.CreateString(program.source), fbb.CreateVector(scenes),
                                    fbb.CreateVector(jobs));
    fb::FinishSceneFileBuffer(fbb, root);
    return std::vector<uint8_t>(fbb.GetBufferPointer(), fbb.GetBufferPointer() + fbb.GetSize());
}

} // namespace rs::sceneio
