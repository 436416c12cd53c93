#include "math/tolerances.h"
#include "sceneio/geometry_io.h"
#include "sceneio/scene_file.h"
#include "schema/vocabulary.h"

#include <cerrno>
#include <cmath>
#include <cstring>
#include <fcntl.h>
#include <glm/geometric.hpp>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

namespace rs::sceneio {

SceneFile::~SceneFile() {
    if (mapping_) munmap(mapping_, size_);
}

SceneFile::SceneFile(SceneFile&& other) noexcept
    : path_(std::move(other.path_)), data_(other.data_), size_(other.size_),
      mapping_(other.mapping_), buffer_(std::move(other.buffer_)), root_(other.root_) {
    other.mapping_ = nullptr;
    other.data_ = nullptr;
    other.root_ = nullptr;
    // A moved vector keeps its heap block, so data_ stays valid for buffered files.
}

namespace {

Expected<const fb::SceneFile*> verify(const uint8_t* data, size_t size, const std::string& name) {
    if (size < 8)
        return makeError(name + ": not a scene file (only " + std::to_string(size) + " bytes)");
    if (!fb::SceneFileBufferHasIdentifier(data)) {
        return makeError(
            name + ": not a RayStorm scene file (no RSB1 identifier; compile the script with rsc)");
    }
    flatbuffers::Verifier::Options options;
    options.max_depth = 64;
    options.max_tables = 10'000'000;
    flatbuffers::Verifier verifier(data, size, options);
    if (!fb::VerifySceneFileBuffer(verifier))
        return makeError(name + ": corrupt scene file (the structure does not verify)");
    const fb::SceneFile* root = fb::GetSceneFile(data);
    if (auto v = validate(*root); !v) return makeError(name + ": " + v.error().message);
    return root;
}

} // namespace

Expected<SceneFile> SceneFile::open(const std::string& path) {
    int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) return makeError("cannot open '" + path + "': " + std::strerror(errno));
    struct stat st {};
    if (fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
        ::close(fd);
        return makeError("cannot read '" + path + "': not a regular file");
    }
    SceneFile file;
    file.path_ = path;
    file.size_ = static_cast<size_t>(st.st_size);
    if (file.size_ > 0) {
        void* m = mmap(nullptr, file.size_, PROT_READ, MAP_PRIVATE, fd, 0);
        if (m == MAP_FAILED) {
            ::close(fd);
            return makeError("cannot map '" + path + "': " + std::strerror(errno));
        }
        file.mapping_ = m;
        file.data_ = static_cast<const uint8_t*>(m);
    }
    ::close(fd);
    auto root = verify(file.data_, file.size_, path);
    if (!root) return root.error();
    file.root_ = *root;
    return file;
}

Expected<SceneFile> SceneFile::fromBuffer(std::vector<uint8_t> buffer, std::string name) {
    SceneFile file;
    file.path_ = std::move(name);
    file.buffer_ = std::move(buffer);
    file.data_ = file.buffer_.data();
    file.size_ = file.buffer_.size();
    auto root = verify(file.data_, file.size_, file.path_);
    if (!root) return root.error();
    file.root_ = *root;
    return file;
}

namespace {

bool finite(const fb::Vec3* v) {
    return v && std::isfinite(v->x()) && std::isfinite(v->y()) && std::isfinite(v->z());
}
bool finite(float f) {
    return std::isfinite(f);
}
glm::dvec3 toGlm(const fb::Vec3& v) {
    return {v.x(), v.y(), v.z()};
}

template <class T> size_t sizeOf(const flatbuffers::Vector<T>* v) {
    return v ? v->size() : 0;
}

using detail::Checker;
using detail::checkGroup;

} // namespace

bool checkAxes(const fb::Axes* a) {
    if (!a || !finite(a->position()) || !finite(a->x()) || !finite(a->y()) || !finite(a->z()) ||
        !finite(a->size()))
        return false;
    const fb::Vec3& s = *a->size();
    return s.x() != 0 && s.y() != 0 && s.z() != 0;
}

bool actorOrNone(int32_t actor, size_t actors) {
    return actor == -1 || (actor >= 0 && size_t(actor) < actors);
}

void checkActor(Checker& check, const fb::Actor& a, const std::string& where) {
    auto track = [&](const flatbuffers::Vector<const fb::Keyframe*>* keys, const char* name,
                     bool size) {
        if (!check(keys && keys->size() >= 1, where + " has no " + name + " track")) return;
        for (const fb::Keyframe* k : *keys) {
            bool ok = finite(k->from()) && finite(k->to()) && k->from() >= 0 &&
                      k->from() <= k->to() && finite(&k->value());
            if (size) ok = ok && k->value().x() != 0 && k->value().y() != 0 && k->value().z() != 0;
            check(ok, where + " has a bad " + name + " key");
        }
    };
    track(a.position(), "position", false);
    track(a.alignment(), "alignment", false);
    track(a.size(), "size", true);
}

void checkSurface(Checker& check, const fb::Surface& sf, size_t pictures, size_t actors,
                  const std::string& where) {
    // Every attribute of the vocabulary: colours finite, numbers within their limits.
    bool ok = true;
#define RS_CHECK_COLOUR(member, keyword, value) ok = ok && finite(sf.member());
    RS_SURFACE_COLOURS(RS_CHECK_COLOUR)
#undef RS_CHECK_COLOUR
#define RS_CHECK_NUMBER(member, keyword, value, lowest, inclusive)                                 \
    ok = ok && vocabulary::withinLimit(sf.member(), lowest, inclusive);
    RS_SURFACE_NUMBERS(RS_CHECK_NUMBER)
#undef RS_CHECK_NUMBER
    check(ok, where + " has a value that is not finite or is out of range");
    if (sf.textures())
        for (const fb::Texture* t : *sf.textures()) {
            bool params = t->parameters() && t->parameters()->size() == 16;
            if (params)
                for (float p : *t->parameters()) params = params && finite(p);
            check(static_cast<int>(t->kind()) <= static_cast<int>(fb::TextureKind::MAX) && params &&
                      checkAxes(t->axes()) && actorOrNone(t->actor(), actors),
                  where + " has a bad texture");
        }
    if (sf.brushes())
        for (const fb::Brush* b : *sf.brushes())
            check(b->picture() < pictures &&
                      static_cast<int>(b->type()) <= static_cast<int>(fb::BrushType::MAX) &&
                      static_cast<int>(b->wrap()) <= static_cast<int>(fb::BrushWrap::MAX) &&
                      checkAxes(b->axes()) && actorOrNone(b->actor(), actors),
                  where + " has a bad brush");
}

void checkPicture(Checker& check, const fb::Picture& p, const std::string& where) {
    uint64_t expected = uint64_t{p.width()} * p.height() * p.channels();
    check(p.width() >= 1 && p.height() >= 1 &&
              uint64_t{p.width()} * p.height() <= (uint64_t{1} << 28) && p.channels() >= 1 &&
              p.channels() <= 4 && p.pixels() && p.pixels()->size() == expected,
          where + " has a size that does not match its pixels");
}

Expected<void> validate(const fb::SceneFile& file) {
    Checker check;
    if (file.format_version() != kFormatVersion) {
        return makeError("scene file format version " + std::to_string(file.format_version()) +
                         ", this rsrun reads version " + std::to_string(kFormatVersion) +
                         " (recompile the script with this rsc)");
    }
    size_t sceneCount = sizeOf(file.scenes());
    size_t pictureCount = sizeOf(file.pictures());
    if (file.pictures())
        for (size_t i = 0; i < pictureCount; ++i)
            checkPicture(check, *file.pictures()->Get(static_cast<flatbuffers::uoffset_t>(i)),
                         "picture " + std::to_string(i));
    if (file.scenes())
        for (size_t si = 0; si < sceneCount && check.problem.empty(); ++si) {
            const fb::Scene& s = *file.scenes()->Get(static_cast<flatbuffers::uoffset_t>(si));
            std::string where = "scene " + std::to_string(si);
            size_t surfaces = sizeOf(s.surfaces());
            size_t actors = sizeOf(s.actors());
            if (s.actors())
                for (size_t i = 0; i < actors; ++i)
                    checkActor(check, *s.actors()->Get(static_cast<flatbuffers::uoffset_t>(i)),
                               where + " actor " + std::to_string(i));
            if (s.surfaces())
                for (size_t i = 0; i < surfaces; ++i)
                    checkSurface(check, *s.surfaces()->Get(static_cast<flatbuffers::uoffset_t>(i)),
                                 pictureCount, actors, where + " surface " + std::to_string(i));
            if (s.lights())
                for (const fb::Light* l : *s.lights()) {
                    bool ok = finite(l->position()) && finite(l->color()) &&
                              finite(l->lookpoint()) && finite(l->direction()) &&
                              finite(l->size()) && finite(l->falloff()) && finite(l->cos_angle()) &&
                              finite(l->falloff_radius()) && actorOrNone(l->actor(), actors) &&
                              actorOrNone(l->lookpoint_actor(), actors) &&
                              static_cast<int>(l->kind()) <= static_cast<int>(fb::LightKind::MAX);
                    check(ok, where + " has a light with a bad value");
                }
            if (s.planes())
                for (const fb::Plane* p : *s.planes()) {
                    check(finite(&p->point()) && finite(&p->normal()) &&
                              glm::length(toGlm(p->normal())) > 0.5,
                          where + " has a plane with a bad point or normal");
                    check(p->surface() < surfaces,
                          where + " has a plane naming a surface out of range");
                }
            size_t planeActors = sizeOf(s.plane_actors());
            check(planeActors == 0 || planeActors == sizeOf(s.planes()),
                  where + " has plane actors that do not match its planes");
            if (s.plane_actors())
                for (int32_t a : *s.plane_actors())
                    check(actorOrNone(a, actors), where + " has a plane with a bad actor");
            check(sizeOf(s.groups()) >= 1, where + " has no geometry group");
            if (s.groups())
                for (const fb::Group* g : *s.groups())
                    check(actorOrNone(g->actor(), actors), where + " has a group with a bad actor");
            if (s.groups())
                for (size_t gi = 0; gi < s.groups()->size(); ++gi)
                    checkGroup(check, *s.groups()->Get(static_cast<flatbuffers::uoffset_t>(gi)),
                               surfaces, where + " group " + std::to_string(gi));
        }
    if (file.jobs())
        for (size_t ji = 0; ji < file.jobs()->size() && check.problem.empty(); ++ji) {
            const fb::Job& j = *file.jobs()->Get(static_cast<flatbuffers::uoffset_t>(ji));
            std::string where = "job " + std::to_string(ji);
            check(j.scene() < sceneCount, where + " names scene " + std::to_string(j.scene()) +
                                              " of " + std::to_string(sceneCount));
            check(j.width() >= 1 && j.width() <= 32768 && j.height() >= 1 && j.height() <= 32768,
                  where + " has a bad resolution");
            check(j.box_left() <= j.box_right() && j.box_right() < j.width() &&
                      j.box_top() <= j.box_bottom() && j.box_bottom() < j.height(),
                  where + " has a render box outside the picture");
            const fb::Camera& c = *j.camera();
            size_t sceneActors =
                j.scene() < sceneCount ? sizeOf(file.scenes()->Get(j.scene())->actors()) : 0;
            check(actorOrNone(c.position_actor(), sceneActors) &&
                      actorOrNone(c.viewpoint_actor(), sceneActors),
                  where + " has a camera moved by an actor its scene does not have");
            bool camOk = finite(c.position()) && finite(c.viewpoint()) && finite(c.viewup()) &&
                         c.fov_x() > 0 && c.fov_x() < 180 && c.fov_y() > 0 && c.fov_y() < 180 &&
                         finite(c.focal_distance()) && finite(c.aperture());
            if (check(camOk, where + " has a bad camera")) {
                glm::dvec3 dir = toGlm(*c.viewpoint()) - toGlm(*c.position());
                glm::dvec3 up = toGlm(*c.viewup());
                bool frame = glm::length(dir) > 0 && glm::length(up) > 0 &&
                             glm::length(glm::cross(glm::normalize(dir), glm::normalize(up))) >=
                                 tolerance::kParallelSine;
                check(frame,
                      where + " has a camera whose view direction is parallel to its up vector");
            }
            const fb::World& w = *j.world();
            check(finite(w.background()) && finite(w.ambient()) && finite(w.fog_color()) &&
                      finite(w.fog_length()) && w.fog_length() >= 0 && finite(w.fog_height()),
                  where + " has a bad world setting");
            auto pictureOrNone = [&](int32_t p) {
                return p == -1 || (p >= 0 && size_t(p) < pictureCount);
            };
            check(pictureOrNone(w.backdrop()) && pictureOrNone(w.reflection_map()),
                  where + " names a backdrop or reflection map that is not in the file");
            const fb::Antialias& a = *j.antialias();
            check(a.samples() >= 1 && a.samples() <= 8 && finite(a.filter_width()) &&
                      a.filter_width() > 0 && finite(a.contrast()),
                  where + " has bad antialiasing settings");
            check(j.distrib_samples() >= 1 && j.distrib_samples() <= 8 &&
                      j.distrib_softshadow() >= 1 && j.distrib_softshadow() <= 8,
                  where + " has bad DISTRIB settings");
            check(finite(j.time_from()) && finite(j.time_to()) && j.time_from() <= j.time_to(),
                  where + " has a bad time interval");
            if (j.outputs())
                for (const fb::Output* o : *j.outputs())
                    check(o->name() && o->name()->size() > 0 &&
                              static_cast<int>(o->format()) <=
                                  static_cast<int>(fb::PictureFormat::MAX),
                          where + " has a bad output");
        }
    if (!check.problem.empty()) return makeError("corrupt scene file: " + check.problem);
    return {};
}

} // namespace rs::sceneio
