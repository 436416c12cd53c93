#include "scene/builder.h"

#include "base/error_codes.h"
#include "image/image.h"
#include "import/import.h"
#include "math/tolerances.h"
#include "scene/search.h"
#include "script/readargs.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <functional>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>
#include <variant>

namespace rs::scene {

namespace {

// Thrown by a handler, caught in SceneBuilder::send: a command failed with this error.
struct CommandFailure {
    ArgError error;
};

[[noreturn]] void fail(std::string message, int code = 0, const ArgItem* at = nullptr) {
    ArgError e{std::move(message), code, 0, 0};
    if (at) e.offset = at->offset, e.length = at->length;
    throw CommandFailure{std::move(e)};
}

void check(const Arguments::Result& r) {
    if (r) throw CommandFailure{*r};
}

std::string upper(std::string_view s) {
    std::string u(s);
    for (char& c : u) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    return u;
}

std::vector<std::string> splitPathList(const std::string& list) {
    std::vector<std::string> dirs;
    size_t start = 0;
    while (start <= list.size()) {
        size_t semi = list.find(';', start);
        if (semi == std::string::npos) semi = list.size();
        if (semi > start) dirs.push_back(list.substr(start, semi - start));
        start = semi + 1;
    }
    return dirs;
}

} // namespace

// The arguments of the command being executed, with typed accessors that fail the command on
// a bad value.
class SceneBuilder::Context {
  public:
    Context(const Arguments& args, const SourceLocation& where) : args_(args), where_(where) {}

    // Where the command came from.
    const SourceLocation& where() const { return where_; }

    bool has(std::string_view name) const { return args_.has(name); }
    bool flag(std::string_view name) const { return args_.flag(name); }
    const ArgItem* item(std::string_view name) const { return args_.item(name); }

    std::string text(std::string_view name) const {
        std::string s;
        check(args_.text(name, s));
        return s;
    }
    int64_t integer(std::string_view name, int64_t fallback) const {
        check(args_.integer(name, fallback));
        return fallback;
    }
    float real(std::string_view name, float fallback) const {
        check(args_.real(name, fallback));
        return fallback;
    }
    glm::vec3 vector(std::string_view name, glm::vec3 fallback) const {
        check(args_.vector(name, fallback));
        return fallback;
    }
    Color color(std::string_view name, Color fallback) const {
        check(args_.color(name, fallback));
        return fallback;
    }
    // A warning about the command, reported once it has run.
    void warn(std::string message, int code) const {
        warnings_.push_back(ArgError{std::move(message), code, 0, 0});
    }
    const std::vector<ArgError>& warnings() const { return warnings_; }

    // A feature of RayStorm's language that this toolchain does not do yet.
    void unsupportedIfGiven(std::string_view name, std::string_view what) const {
        if (has(name)) {
            fail(std::string(name) + " (" + std::string(what) + ") is not supported yet", 0,
                 item(name));
        }
    }

  private:
    const Arguments& args_;
    SourceLocation where_;
    mutable std::vector<ArgError> warnings_;
};

struct SceneBuilder::Handler {
    const char* name;
    const char* templ;
    std::function<Reply(SceneBuilder&, const Context&)> run;
    Template parsed;
};

struct CommandTable {
    using B = SceneBuilder;
    using C = B::Context;

    static Surface& currentSurface(B& b) {
        if (!b.currentSurface_)
            fail("no surface defined: give NEWSURFACE before surface attributes",
                 err::kSurfaceUndefined);
        b.sceneChanged_ = true;
        return b.scene_.surfaces[*b.currentSurface_];
    }

    static uint32_t surfaceIndex(B& b, const C& c, std::string_view arg) {
        std::string name = c.text(arg);
        auto it = b.surfaceNames_.find(name);
        if (it == b.surfaceNames_.end())
            fail("surface " + quote(name) + " is not defined", err::kSurfaceUndefined, c.item(arg));
        return it->second;
    }

    // The actor an argument names, if given (error 23 for a name no NEWACTOR defined).
    static std::optional<uint32_t> actorIndex(B& b, const C& c, std::string_view arg) {
        if (!c.has(arg)) return std::nullopt;
        std::string name = c.text(arg);
        auto it = b.actorNames_.find(name);
        if (it == b.actorNames_.end())
            fail("actor " + quote(name) + " is not defined (give NEWACTOR first)",
                 err::kActorUndefined, c.item(arg));
        return it->second;
    }

    // The group the geometry of `actor` goes into: the static group, or the actor's own.
    static Group& groupFor(B& b, std::optional<uint32_t> actor) {
        if (!actor) return b.scene_.group;
        for (Group& g : b.scene_.actorGroups)
            if (g.actor == actor) return g;
        b.scene_.actorGroups.emplace_back();
        b.scene_.actorGroups.back().actor = actor;
        return b.scene_.actorGroups.back();
    }

    // POSITION, ALIGNMENT and SIZE: a key for the current actor's track.
    static Reply keyframe(B& b, const C& c, std::vector<Keyframe> Actor::*track,
                          std::string_view valueArg) {
        if (!b.currentActor_)
            fail("no actor defined: give NEWACTOR before " + std::string(valueArg) + " keys",
                 err::kActorUndefined);
        Keyframe k;
        k.from = c.real("FROM", 0.0f);
        k.to = c.real("TO", 0.0f);
        if (k.from < 0 || k.to < 0)
            fail("FROM and TO must not be negative", err::kTimeInterval,
                 c.item(k.from < 0 ? "FROM" : "TO"));
        if (k.from > k.to) fail("FROM is later than TO", err::kTimeInterval, c.item("FROM"));
        k.value = std::string(valueArg) == "SIZE" ? axisSize(c, valueArg, glm::vec3(1.0f))
                                                  : c.vector(valueArg, {});
        if (c.has("TYPE")) {
            std::string type = upper(c.text("TYPE"));
            if (type == "SPLINE")
                k.spline = true;
            else if (type != "LINEAR")
                fail("unknown interpolation " + quote(c.text("TYPE")) + " (LINEAR or SPLINE)",
                     err::kInterpolation, c.item("TYPE"));
        }
        (b.scene_.actors[*b.currentActor_].*track).push_back(k);
        b.sceneChanged_ = true;
        return {};
    }

    // Reads a picture once per file, however many brushes, backdrops or objects name it.
    static uint32_t readPicture(B& b, const C& c, const std::string& path, std::string_view arg) {
        std::error_code ec;
        std::string key = std::filesystem::weakly_canonical(path, ec).string();
        if (ec) key = path;
        if (auto it = b.picturesByPath_.find(key); it != b.picturesByPath_.end()) return it->second;
        auto image = readImage(path);
        if (!image) fail(image.error().message, err::kPictureRead, c.item(arg));
        b.program_.pictures.push_back(
            {path, image->width, image->height, image->channels, std::move(image->pixels)});
        uint32_t index = static_cast<uint32_t>(b.program_.pictures.size() - 1);
        b.picturesByPath_[key] = index;
        b.noteDependency(path);
        return index;
    }

    static std::string triedPlaces(const std::string& name, const std::string& scriptDir,
                                   const std::vector<std::string>& pathList) {
        std::string tried;
        for (const std::string& p : searchCandidates(name, scriptDir, pathList))
            tried += (tried.empty() ? "" : ", ") + p;
        return tried;
    }

    // Finds a picture named by an argument on the brush path and reads it; `notFound` is the
    // RayStorm number for a file that is not there (9 for brushes, 11 for backdrops and
    // reflection maps).
    static uint32_t loadPicture(B& b, const C& c, std::string_view arg, int notFound) {
        std::string name = c.text(arg);
        auto path = findFile(name, b.options_.scriptDirectory, b.brushPath_);
        if (!path)
            fail("cannot find picture " + quote(name) + " (looked for " +
                     triedPlaces(name, b.options_.scriptDirectory, b.brushPath_) + ")",
                 notFound, c.item(arg));
        return readPicture(b, c, *path, arg);
    }

    // A picture named inside an object file, on the brush path.
    static std::optional<uint32_t> objectPicture(B& b, const C& c, const std::string& name) {
        auto path = findFile(name, b.options_.scriptDirectory, b.brushPath_);
        if (!path) return std::nullopt;
        return readPicture(b, c, *path, "NAME");
    }

    // The surface an imported surface becomes: its attributes, its textures (built in, by
    // name) and its brushes (read from the brush path).
    static Surface importedSurface(B& b, const C& c, const std::string& object,
                                   const import::Surface& in, std::optional<uint32_t> actor) {
        Surface s;
        s.name = object + ":" + in.name;
        static_cast<vocabulary::SurfaceAttributes&>(s) = in.attributes;
        for (const import::BrushRef& br : in.brushes) {
            if (br.type == import::BrushType::Reflection) {
                c.warn("'" + in.name + "' has an Imagine reflection brush (" + br.file +
                           "), which RayStorm never rendered; skipped",
                       0);
                continue;
            }
            auto picture = objectPicture(b, c, br.file);
            if (!picture)
                fail("brush " + quote(br.file) + " of " + quote(in.name) +
                         " not found on the brush path",
                     err::kBrushOpen, c.item("NAME"));
            Brush brush;
            brush.picture = *picture;
            brush.mapping.type = static_cast<texture::BrushType>(br.type);
            brush.mapping.wrap = static_cast<texture::BrushWrap>(br.wrap);
            brush.mapping.repeat = br.repeat, brush.mapping.mirror = br.mirror;
            brush.mapping.axes = {br.pos, br.xAxis, br.yAxis, br.zAxis, br.size};
            brush.actor = actor;
            s.brushes.push_back(brush);
        }
        for (const import::TextureRef& t : in.textures) {
            auto kind = texture::kindFromFileName(t.file);
            if (!kind)
                fail("texture " + quote(t.file) + " of " + quote(in.name) +
                         " is not one of the built-in Imagine textures",
                     err::kTextureOpen, c.item("NAME"));
            Texture tex;
            tex.kind = *kind;
            std::copy(t.params.begin(), t.params.end(), tex.parameters.begin());
            tex.axes = {t.pos, t.xAxis, t.yAxis, t.zAxis, t.size};
            tex.actor = actor;
            if (tex.axes.size.x == 0 || tex.axes.size.y == 0 || tex.axes.size.z == 0)
                fail("texture " + quote(t.file) + " of " + quote(in.name) +
                         " has a zero axis length",
                     err::kObjectRead, c.item("NAME"));
            s.textures.push_back(tex);
        }
        return s;
    }

    static void loadObject(B& b, const C& c) {
        std::string name = c.text("NAME");
        auto actor = actorIndex(b, c, "ACTOR");
        import::Placement placement;
        placement.pos = glm::dvec3(c.vector("POS", glm::vec3(0.0f)));
        placement.alignDegrees = glm::dvec3(c.vector("ALIGN", glm::vec3(0.0f)));
        placement.scale = glm::dvec3(axisSize(c, "SCALE", glm::vec3(1.0f)));
        std::optional<uint32_t> replacement;
        if (c.has("SURFACE")) replacement = surfaceIndex(b, c, "SURFACE");

        auto path = findFile(name, b.options_.scriptDirectory, b.objectPath_);
        if (!path)
            fail("cannot find object " + quote(name) + " (looked for " +
                     triedPlaces(name, b.options_.scriptDirectory, b.objectPath_) + ")",
                 err::kObjectOpen, c.item("NAME"));
        auto object = import::importObjectFile(*path, placement);
        if (!object)
            fail(object.error().message,
                 object.error().code ? object.error().code : err::kObjectRead, c.item("NAME"));
        b.noteDependency(*path);
        for (const std::string& w : object->warnings) c.warn(w, 0);

        std::string stem = std::filesystem::path(name).stem().string();
        std::vector<uint32_t> surfaceOf;
        for (const import::Surface& in : object->surfaces) {
            if (replacement) {
                surfaceOf.push_back(*replacement);
                continue;
            }
            b.scene_.surfaces.push_back(importedSurface(b, c, stem, in, actor));
            surfaceOf.push_back(static_cast<uint32_t>(b.scene_.surfaces.size() - 1));
        }
        auto surface = [&](uint32_t i) {
            if (i >= surfaceOf.size())
                fail("object names a surface it does not define", err::kObjectRead, c.item("NAME"));
            return surfaceOf[i];
        };

        Group& g = groupFor(b, actor);
        uint64_t dropped = 0;
        for (const import::Mesh& m : object->meshes) {
            uint32_t base = static_cast<uint32_t>(g.vertices.size());
            g.vertices.insert(g.vertices.end(), m.vertices.begin(), m.vertices.end());
            if (m.normals.size() == m.vertices.size())
                g.normals.insert(g.normals.end(), m.normals.begin(), m.normals.end());
            else
                g.normals.resize(g.vertices.size(), glm::vec3(0.0f));
            for (const import::Triangle& t : m.triangles) {
                Triangle tri;
                tri.v = {base + t.v[0], base + t.v[1], base + t.v[2]};
                tri.surface = surface(t.surface);
                tri.smooth = t.smooth && m.normals.size() == m.vertices.size();
                g.triangles.push_back(tri);
            }
            dropped += m.degenerateDropped;
        }
        if (dropped > 0)
            c.warn(std::to_string(dropped) + " degenerate triangle" + (dropped == 1 ? "" : "s") +
                       " of " + quote(name) + " dropped (points repeated or on one line)",
                   err::kTriangle);
        for (const import::Sphere& sp : object->spheres)
            g.spheres.push_back({sp.center, sp.radius, surface(sp.surface)});
        for (const import::Plane& p : object->planes)
            b.scene_.planes.push_back({p.point, p.normal, surface(p.surface), actor});
        // An NFF scene's lights come with it. NFF gives them all the same brightness; as the
        // SPD's own notes suggest, each gets 1/sqrt(number of lights) so the sum stays sane.
        if (!object->lights.empty()) {
            float scale = 1.0f / std::sqrt(static_cast<float>(object->lights.size()));
            for (const import::Light& l : object->lights) {
                Light light;
                light.position = l.position;
                light.color = l.color * scale;
                light.shadow = true;
                light.actor = actor;
                b.scene_.lights.push_back(light);
            }
        }
        b.sceneChanged_ = true;
    }

    static glm::vec3 axisSize(const C& c, std::string_view arg, glm::vec3 fallback) {
        glm::vec3 size = c.vector(arg, fallback);
        if (size.x == 0 || size.y == 0 || size.z == 0)
            fail(std::string(arg) + " must not have a zero component", err::kVector, c.item(arg));
        return size;
    }

    static Reply colorAttribute(B& b, const C& c, Color Surface::*field) {
        Surface& s = currentSurface(b);
        s.*field = c.color("COLOR", s.*field);
        return {};
    }

    static Reply valueAttribute(B& b, const C& c, float Surface::*field, float lowest,
                                bool inclusive) {
        Surface& s = currentSurface(b);
        float v = c.real("VALUE", s.*field);
        if (!vocabulary::withinLimit(v, lowest, inclusive)) {
            std::string limit = lowest == 0.0f
                                    ? (inclusive ? "zero or positive" : "positive")
                                    : (inclusive ? "at least " : "above ") + std::to_string(lowest);
            fail("VALUE must be " + limit + ", not " + quote(c.item("VALUE")->text), 0,
                 c.item("VALUE"));
        }
        s.*field = v;
        return {};
    }

    static void validateCamera(const Camera& cam, const ArgItem* at) {
        glm::dvec3 dir = glm::dvec3(cam.viewpoint) - glm::dvec3(cam.position);
        double len = glm::length(dir);
        glm::dvec3 up(cam.viewup);
        if (len <= 0 || glm::length(up) <= 0 ||
            glm::length(glm::cross(dir / len, glm::normalize(up))) < tolerance::kParallelSine) {
            fail("view direction and up vector are parallel (or one is zero)", err::kViewUp, at);
        }
    }

    static void commonLight(B& b, const C& c, Light& l) {
        l.position = c.vector("POS", l.position);
        l.color = c.color("COLOR", l.color);
        l.size = c.real("SIZE", l.size);
        if (l.size < 0) fail("SIZE must not be negative", 0, c.item("SIZE"));
        l.shadow = c.flag("SHADOW");
        l.falloff = c.real("FALLOFF", l.falloff);
        if (l.falloff < 0) fail("FALLOFF must not be negative", 0, c.item("FALLOFF"));
        l.actor = actorIndex(b, c, "ACTOR");
        c.unsupportedIfGiven("SHADOWMAP", "shadow maps");
        c.unsupportedIfGiven("SHADOWMAPSIZE", "shadow maps");
        // NOSTAR and NOFLARES are accepted: they only matter for STAR and FLARE, which are
        // rejected themselves.
    }

    static Reply unsupported(const std::string& what) { fail(what + " are not supported yet"); }

    // What make() adds commands with: add(name, template, handler), and notYet for a command
    // that is recognised but not built (a located error).
    struct Adder {
        std::vector<B::Handler>& table;
        template <class Fn> void operator()(const char* name, const char* templ, Fn fn) {
            table.push_back({name, templ, fn, parseTemplate(templ)});
        }
        void notYet(const char* name, const char* templ, const char* what) {
            (*this)(name, templ,
                    [w = std::string(what)](B&, const C&) -> Reply { return unsupported(w); });
        }
    };

    // Commands for the picture and how it is made: screen, camera, world, sampling.
    static void addPictureCommands(Adder& add) {
        add("SETSCREEN", "RESX/N/A,RESY/N/A,COLORS/N", [](B& b, const C& c) -> Reply {
            int64_t x = c.integer("RESX", 0), y = c.integer("RESY", 0);
            constexpr int64_t kMax = 32768;
            if (x < 1 || x > kMax)
                fail("RESX must be 1.." + std::to_string(kMax), err::kScreenResolution,
                     c.item("RESX"));
            if (y < 1 || y > kMax)
                fail("RESY must be 1.." + std::to_string(kMax), err::kScreenResolution,
                     c.item("RESY"));
            c.integer("COLORS", 0); // accepted and ignored, as in the original
            b.settings_.width = static_cast<uint32_t>(x);
            b.settings_.height = static_cast<uint32_t>(y);
            return {};
        });
        add("SETCAMERA",
            "POS/A,VIEWPOINT,VIEWUP,FX,FY,FOCALDIST,APERTURE,POSACTOR,VIEWACTOR,FASTDOF/S",
            [](B& b, const C& c) -> Reply {
                Camera cam = b.settings_.camera;
                cam.position = c.vector("POS", cam.position);
                cam.viewpoint = c.vector("VIEWPOINT", cam.viewpoint);
                cam.viewup = c.vector("VIEWUP", cam.viewup);
                cam.fovX = c.real("FX", cam.fovX);
                cam.fovY = c.real("FY", cam.fovY);
                cam.focalDistance = c.real("FOCALDIST", cam.focalDistance);
                cam.aperture = c.real("APERTURE", cam.aperture);
                for (const char* fov : {"FX", "FY"}) {
                    float v = fov[1] == 'X' ? cam.fovX : cam.fovY;
                    if (!(v > 0 && v < 180))
                        fail(std::string(fov) + " must be between 0 and 180 degrees", 0,
                             c.item(fov));
                }
                if (cam.focalDistance <= 0)
                    fail("FOCALDIST must be positive", 0, c.item("FOCALDIST"));
                if (cam.aperture < 0) fail("APERTURE must not be negative", 0, c.item("APERTURE"));
                cam.positionActor = actorIndex(b, c, "POSACTOR");
                cam.viewActor = actorIndex(b, c, "VIEWACTOR");
                c.unsupportedIfGiven("FASTDOF", "post-process depth of field");
                validateCamera(cam, c.item("POS"));
                b.settings_.camera = cam;
                return {};
            });
        add("SETWORLD", "BACK/A,AMBIENT,RANDJIT/S,BACKDROP,FOGLEN,FOGHEIGHT,FOGCOLOR,REFLMAP",
            [](B& b, const C& c) -> Reply {
                World& w = b.settings_.world;
                World n = w;
                n.background = c.color("BACK", n.background);
                n.ambient = c.color("AMBIENT", n.ambient);
                // RANDJIT can only be switched on; CLEANUP clears it (docs/language.md,
                // "Scene and rendering").
                if (c.flag("RANDJIT")) n.randomJitter = true;
                n.fogLength = c.real("FOGLEN", n.fogLength);
                if (n.fogLength < 0) fail("FOGLEN must not be negative", 0, c.item("FOGLEN"));
                n.fogHeight = c.real("FOGHEIGHT", n.fogHeight);
                n.fogColor = c.color("FOGCOLOR", n.fogColor);
                if (c.has("BACKDROP"))
                    n.backdrop = loadPicture(b, c, "BACKDROP", err::kPictureOpen);
                // Read at once, as the original did (so BRUSHPATH must come first).
                if (c.has("REFLMAP"))
                    n.reflectionMap = loadPicture(b, c, "REFLMAP", err::kPictureOpen);
                w = n;
                return {};
            });
        add("ANTIALIAS", "SAMPLES/N/A,WIDTH,CONTRAST", [](B& b, const C& c) -> Reply {
            int64_t n = c.integer("SAMPLES", 1);
            if (n < 1 || n > 8) fail("SAMPLES must be 1..8", err::kAntialias, c.item("SAMPLES"));
            Antialias a = b.settings_.antialias;
            a.samples = static_cast<uint32_t>(n);
            a.filterWidth = c.real("WIDTH", a.filterWidth);
            if (a.filterWidth <= 0) fail("WIDTH must be positive", 0, c.item("WIDTH"));
            a.contrast = c.color("CONTRAST", a.contrast);
            b.settings_.antialias = a;
            return {};
        });
        add("DISTRIB", "SAMPLES/N,SOFTSHADOW/N,ADAPTIVE/S", [](B& b, const C& c) -> Reply {
            int64_t s = c.integer("SAMPLES", 1), ss = c.integer("SOFTSHADOW", 1);
            if (s < 1 || s > 8) fail("SAMPLES must be 1..8", err::kDistrib, c.item("SAMPLES"));
            if (ss < 1 || ss > 8)
                fail("SOFTSHADOW must be 1..8", err::kDistrib, c.item("SOFTSHADOW"));
            b.settings_.distribSamples = static_cast<uint32_t>(s);
            b.settings_.distribSoftShadow = static_cast<uint32_t>(ss);
            b.settings_.adaptiveSoftShadow = c.flag("ADAPTIVE");
            return {};
        });
    }

    // Commands for jobs and their outputs, search paths and the session.
    static void addJobCommands(Adder& add) {
        add("STARTRENDER",
            "QUICK/S,DEPTH/N,FROM,TO,LEFT/N,TOP/N,RIGHT/N,BOTTOM/N,MINOBJECTS/N,HYPERSTEP",
            [](B& b, const C& c) -> Reply {
                int64_t depth = c.integer("DEPTH", b.octreeDepth_);
                if (depth < 0 || depth > 10)
                    fail("DEPTH must be 0..10", err::kOctreeDepth, c.item("DEPTH"));
                int64_t minObjects = c.integer("MINOBJECTS", b.minObjects_);
                if (minObjects < 0)
                    fail("MINOBJECTS must not be negative", 0, c.item("MINOBJECTS"));
                float hyperstep = c.real("HYPERSTEP", b.hyperstep_);
                if (hyperstep <= 0) fail("HYPERSTEP must be positive", 0, c.item("HYPERSTEP"));
                Job job = b.settings_;
                job.timeFrom = c.real("FROM", 0.0f);
                job.timeTo = c.real("TO", 0.0f);
                if (job.timeFrom > job.timeTo)
                    fail("FROM is later than TO", err::kTimeInterval, c.item("FROM"));
                if (job.timeFrom < 0)
                    fail("FROM must not be negative", err::kTimeInterval, c.item("FROM"));
                int64_t w = job.width, h = job.height;
                int64_t left = std::clamp<int64_t>(c.integer("LEFT", 0), 0, w - 1);
                int64_t top = std::clamp<int64_t>(c.integer("TOP", 0), 0, h - 1);
                int64_t right = std::clamp<int64_t>(c.integer("RIGHT", w - 1), 0, w - 1);
                int64_t bottom = std::clamp<int64_t>(c.integer("BOTTOM", h - 1), 0, h - 1);
                if (left > right) fail("LEFT is right of RIGHT", err::kRegion, c.item("LEFT"));
                if (top > bottom) fail("TOP is below BOTTOM", err::kRegion, c.item("TOP"));
                job.left = static_cast<uint32_t>(left), job.top = static_cast<uint32_t>(top);
                job.right = static_cast<uint32_t>(right),
                job.bottom = static_cast<uint32_t>(bottom);
                job.quick = c.flag("QUICK");
                // DEPTH, MINOBJECTS and HYPERSTEP persist to later renders (docs/language.md,
                // "Scene and rendering").
                b.octreeDepth_ = static_cast<uint32_t>(depth);
                if (c.has("DEPTH")) b.octreeDepthGiven_ = true;
                b.minObjects_ = static_cast<uint32_t>(minObjects);
                b.hyperstep_ = hyperstep;
                job.hyperstep = hyperstep;
                job.sourceLine = c.where().line;
                job.scene = b.snapshot();
                b.program_.jobs.push_back(std::move(job));
                b.lastJob_ = b.program_.jobs.size() - 1;
                return {};
            });
        add("SAVEPIC", "NAME/A,FORMAT", [](B& b, const C& c) -> Reply {
            if (!b.lastJob_)
                fail("no picture rendered: SAVEPIC needs a STARTRENDER first", err::kNoPicture);
            Output out;
            out.name = c.text("NAME");
            if (out.name.empty()) fail("NAME must not be empty", 0, c.item("NAME"));
            if (c.has("FORMAT")) {
                auto f = formatFromName(c.text("FORMAT"));
                if (!f)
                    fail("unknown picture format " + quote(c.text("FORMAT")) +
                             " (known: ILBM, PNG, TGA, JPEG)",
                         err::kPictureFormat, c.item("FORMAT"));
                out.format = *f;
            } else {
                // The original always wrote its default (ILBM); we take the format a name's
                // extension asks for and fall back to ILBM (docs/compatibility.md).
                out.format = formatFromExtension(out.name).value_or(ImageFormat::Ilbm);
            }
            b.program_.jobs[*b.lastJob_].outputs.push_back(std::move(out));
            return {};
        });
        add("CLEANUP", "", [](B& b, const C&) -> Reply {
            b.resetAll();
            return {};
        });
        add("BRUSHPATH", "NAME/A", [](B& b, const C& c) -> Reply {
            b.brushPath_ = splitPathList(c.text("NAME"));
            return {};
        });
        add("TEXTUREPATH", "NAME/A", [](B& b, const C& c) -> Reply {
            b.texturePath_ = splitPathList(c.text("NAME"));
            return {};
        });
        add("OBJECTPATH", "NAME/A", [](B& b, const C& c) -> Reply {
            b.objectPath_ = splitPathList(c.text("NAME"));
            return {};
        });
        add("GETERRORSTR", "ERRNUM/N/A", [](B&, const C& c) -> Reply {
            int64_t n = c.integer("ERRNUM", 0);
            auto text = errorText(static_cast<int>(n));
            if (!text || n < 0 || n > 1000)
                fail("there is no RayStorm error " + std::to_string(n), err::kErrorNumber,
                     c.item("ERRNUM"));
            return Reply{0, std::string(*text), false};
        });
        add("QUIT", "", [](B& b, const C&) -> Reply {
            b.quit_ = true;
            return Reply{0, "", true};
        });
        add("WINTOFRONT", "", [](B&, const C&) -> Reply { return {}; });
    }

    // Commands for lights (and the lens effects still to come).
    static void addLightCommands(Adder& add) {
        add("POINTLIGHT",
            "POS/A,COLOR,SIZE,SHADOW/S,ACTOR,FALLOFF,NOSTAR/S,NOFLARES/S,SHADOWMAP/S,SHADOWMAPSIZE/"
            "N",
            [](B& b, const C& c) -> Reply {
                Light l;
                commonLight(b, c, l);
                b.scene_.lights.push_back(l);
                b.sceneChanged_ = true;
                return {};
            });
        add("SPOTLIGHT",
            "POS/A,COLOR,LOOKPOINT,ANGLE,SIZE,SHADOW/S,ACTOR,LOOKP_ACTOR,FALLOFF,NOSTAR/S,"
            "NOFLARES/S,SHADOWMAP/S,SHADOWMAPSIZE/N,FALLOFFRADIUS",
            [](B& b, const C& c) -> Reply {
                Light l;
                l.kind = LightKind::Spot;
                commonLight(b, c, l);
                l.lookpoint = c.vector("LOOKPOINT", l.lookpoint);
                if (glm::length(l.lookpoint - l.position) <= 0)
                    fail("LOOKPOINT must differ from POS", err::kVector, c.item("LOOKPOINT"));
                if (c.has("ANGLE")) {
                    float a = c.real("ANGLE", 45);
                    if (a < 0 || a > 180) fail("ANGLE must be 0..180 degrees", 0, c.item("ANGLE"));
                    l.cosAngle = static_cast<float>(std::cos(glm::radians(double(a))));
                }
                l.falloffRadius = c.real("FALLOFFRADIUS", l.falloffRadius);
                if (l.falloffRadius < 0 || l.falloffRadius > 1)
                    fail("FALLOFFRADIUS must be 0..1", 0, c.item("FALLOFFRADIUS"));
                l.lookActor = actorIndex(b, c, "LOOKP_ACTOR");
                b.scene_.lights.push_back(l);
                b.sceneChanged_ = true;
                return {};
            });
        add("DIRECTIONALLIGHT",
            "POS/A,DIR,COLOR,SIZE,SHADOW/S,ACTOR,FALLOFF,NOSTAR/S,NOFLARES/S,SHADOWMAP/S,"
            "SHADOWMAPSIZE/N",
            [](B& b, const C& c) -> Reply {
                Light l;
                l.kind = LightKind::Directional;
                commonLight(b, c, l);
                l.direction = c.vector("DIR", l.direction);
                if (glm::length(l.direction) <= 0)
                    fail("DIR must not be zero", err::kVector, c.item("DIR"));
                b.scene_.lights.push_back(l);
                b.sceneChanged_ = true;
                return {};
            });
        add.notYet("FLARE", "POS/A,RADIUS/A,COLOR,TYPE,FUNCTION,EDGES/N,TILT", "lens flares");
        add.notYet("STAR",
                   "SPIKES/N,RADIUS,HALORADIUS,INNERHALORADIUS,RANGE,RANDOM_SEED/N,TILT,COLOR,"
                   "RINGCOLOR,NOISE,BRIGHTNESS",
                   "light stars");
    }

    // Commands for surfaces, their attributes, textures and brushes.
    static void addSurfaceCommands(Adder& add) {
        add("NEWSURFACE", "NAME/A,BRIGHT/S", [](B& b, const C& c) -> Reply {
            Surface s;
            s.name = c.text("NAME");
            s.bright = c.flag("BRIGHT");
            b.scene_.surfaces.push_back(s);
            uint32_t index = static_cast<uint32_t>(b.scene_.surfaces.size() - 1);
            b.surfaceNames_[s.name] = index;
            b.currentSurface_ = index;
            b.sceneChanged_ = true;
            return {};
        });
        // One command per attribute of the vocabulary (schema/vocabulary.h).
#define RS_COLOUR_COMMAND(member, keyword, value)                                                  \
    add(#keyword, "COLOR/A",                                                                       \
        [](B& b, const C& c) { return colorAttribute(b, c, &Surface::member); });
        RS_SURFACE_COLOURS(RS_COLOUR_COMMAND)
#undef RS_COLOUR_COMMAND
#define RS_NUMBER_COMMAND(member, keyword, value, lowest, inclusive)                               \
    add(#keyword, "VALUE/A", [](B& b, const C& c) {                                                \
        return valueAttribute(b, c, &Surface::member, lowest, inclusive);                          \
    });
        RS_SURFACE_NUMBERS(RS_NUMBER_COMMAND)
#undef RS_NUMBER_COMMAND
        add("IMTEXTURE",
            "NAME/A,POS,ALIGN,SIZE,P1,P2,P3,P4,P5,P6,P7,P8,P9,P10,P11,P12,P13,P14,P15,P16,ACTOR",
            [](B& b, const C& c) -> Reply {
                std::string name = c.text("NAME");
                auto kind = texture::kindFromFileName(name);
                if (!kind) {
                    std::string known;
                    for (std::string_view k : texture::knownTextureNames())
                        known += (known.empty() ? "" : ", ") + std::string(k);
                    fail("unknown Imagine texture " + quote(name) + "; the built-in textures are " +
                             known + " (third-party .itx modules are m68k code and cannot be run)",
                         err::kTextureOpen, c.item("NAME"));
                }
                Texture t;
                t.kind = *kind;
                t.actor = actorIndex(b, c, "ACTOR");
                // Omitted axes take the modules' own defaults: origin, no rotation, size 32.
                glm::vec3 pos = c.vector("POS", glm::vec3(0.0f));
                glm::vec3 align = c.vector("ALIGN", glm::vec3(0.0f));
                glm::vec3 size = axisSize(c, "SIZE", glm::vec3(32.0f));
                t.axes = texture::axesFromAlign(pos, align, size);
                std::array<std::optional<float>, texture::kParameterSlots> given;
                unsigned used = texture::parameterCount(*kind);
                for (int k = 0; k < texture::kParameterSlots; ++k) {
                    std::string p = "P" + std::to_string(k + 1);
                    if (!c.has(p)) continue;
                    given[k] = c.real(p, 0.0f);
                    if (static_cast<unsigned>(k) >= used)
                        c.warn(p + " is not a parameter of the " +
                                   std::string(texture::textureName(*kind)) + " texture (it has " +
                                   std::to_string(used) + "); ignored",
                               0);
                }
                t.parameters = texture::parametersWithDefaults(*kind, given);
                currentSurface(b).textures.push_back(t);
                return {};
            });
        add.notYet("HYPERTEXTURE", "TYPE/A,POS,ALIGN,SIZE,P1,P2,P3,ACTOR", "hypertextures");
        add("BRUSH", "NAME/A,TYPE/A,WRAP/A,POS/A,ALIGN/A,SIZE/A,REPEAT/S,MIRROR/S,SOFT/S,ACTOR",
            [](B& b, const C& c) -> Reply {
                currentSurface(b);
                Brush brush;
                auto type = texture::brushTypeFromName(c.text("TYPE"));
                if (!type)
                    fail("unknown brush type " + quote(c.text("TYPE")) +
                             " (COLOR, REFLECT, FILTER, ALTITUDE or SPECULAR)",
                         err::kBrushType, c.item("TYPE"));
                auto wrap = texture::brushWrapFromName(c.text("WRAP"));
                if (!wrap)
                    fail("unknown brush wrapping " + quote(c.text("WRAP")) +
                             " (FLAT, WRAPX, WRAPY or WRAPXY)",
                         err::kBrushWrap, c.item("WRAP"));
                brush.actor = actorIndex(b, c, "ACTOR");
                brush.mapping.type = *type;
                brush.mapping.wrap = *wrap;
                brush.mapping.axes = texture::axesFromAlign(
                    c.vector("POS", {}), c.vector("ALIGN", {}), axisSize(c, "SIZE", {}));
                brush.mapping.repeat = c.flag("REPEAT");
                brush.mapping.mirror = c.flag("MIRROR");
                brush.mapping.soft = c.flag("SOFT");
                if (brush.mapping.mirror && !brush.mapping.repeat)
                    c.warn("MIRROR only matters with REPEAT", 0);
                brush.picture = loadPicture(b, c, "NAME", err::kBrushOpen);
                currentSurface(b).brushes.push_back(brush);
                return {};
            });
    }

    // Commands for objects: primitives and object files.
    static void addObjectCommands(Adder& add) {
        add("SPHERE", "SURF/A,POS/A,RADIUS/A,ACTOR,FUZZY,INVERTED/S",
            [](B& b, const C& c) -> Reply {
                Sphere s;
                s.surface = surfaceIndex(b, c, "SURF");
                s.center = c.vector("POS", s.center);
                s.radius = c.real("RADIUS", 1);
                if (!(s.radius > 0)) fail("RADIUS must be positive", 0, c.item("RADIUS"));
                auto actor = actorIndex(b, c, "ACTOR");
                if (c.real("FUZZY", 0) != 0) c.unsupportedIfGiven("FUZZY", "hypertextures");
                groupFor(b, actor).spheres.push_back(s);
                b.sceneChanged_ = true;
                return {};
            });
        add("PLANE", "SURF/A,POS,NORM,ACTOR", [](B& b, const C& c) -> Reply {
            Plane p;
            p.surface = surfaceIndex(b, c, "SURF");
            p.point = c.vector("POS", p.point);
            glm::vec3 n = c.vector("NORM", p.normal);
            if (glm::length(n) <= 0) fail("NORM must not be zero", err::kVector, c.item("NORM"));
            // The original used NORM as given; a non-unit normal only made the shading wrong.
            p.normal = glm::normalize(n);
            p.actor = actorIndex(b, c, "ACTOR");
            b.scene_.planes.push_back(p);
            b.sceneChanged_ = true;
            return {};
        });
        add("TRIANGLE", "SURF/A,P1/A,P2/A,P3/A,N1,N2,N3,ACTOR", [](B& b, const C& c) -> Reply {
            uint32_t surface = surfaceIndex(b, c, "SURF");
            glm::vec3 p[3] = {c.vector("P1", {}), c.vector("P2", {}), c.vector("P3", {})};
            int normals = c.has("N1") + c.has("N2") + c.has("N3");
            if (normals != 0 && normals != 3)
                fail("give all three vertex normals N1, N2, N3 or none", 0,
                     c.item(c.has("N1") ? (c.has("N2") ? "N2" : "N1") : "N3"));
            glm::vec3 n[3] = {c.vector("N1", {}), c.vector("N2", {}), c.vector("N3", {})};
            auto actor = actorIndex(b, c, "ACTOR");
            for (int k = 0; normals == 3 && k < 3; ++k) {
                const char* name = k == 0 ? "N1" : k == 1 ? "N2" : "N3";
                if (glm::length(n[k]) <= 0)
                    fail(std::string(name) + " must not be zero", err::kVector, c.item(name));
                n[k] = glm::normalize(n[k]);
            }
            if (tolerance::degenerateTriangle(p[0], p[1], p[2])) {
                // The original accepted these silently and never hit them (its error 4 never
                // fired); we drop them and say so.
                c.warn("degenerate triangle (its points are repeated or on one line); dropped",
                       err::kTriangle);
                return {};
            }
            Group& g = groupFor(b, actor);
            Triangle t;
            t.surface = surface;
            t.smooth = normals == 3;
            for (int k = 0; k < 3; ++k) {
                t.v[k] = static_cast<uint32_t>(g.vertices.size());
                g.vertices.push_back(p[k]);
                g.normals.push_back(normals == 3 ? n[k] : glm::vec3(0.0f));
            }
            g.triangles.push_back(t);
            b.sceneChanged_ = true;
            return {};
        });
        add.notYet("BOX", "SURF/A,POS/A,LOWBOUNDS,HIGHBOUNDS,ALIGN,ACTOR,INVERTED/S", "boxes");
        add.notYet("CYLINDER", "SURF/A,POS,SIZE,ALIGN,ACTOR,INVERTED/S,OPENTOP/S,OPENBOTTOM/S",
                   "cylinders");
        add.notYet("CONE", "SURF/A,POS,SIZE,ALIGN,ACTOR,INVERTED/S,OPENBOTTOM/S", "cones");
        add.notYet(
            "SOR",
            "SURF/A,POINTS/M/A,POS,SIZE,ALIGN,ACTOR,ACCURATE/S,INVERTED/S,OPENTOP/S,OPENBOTTOM/S",
            "surfaces of revolution");
        add.notYet("CSG", "OPERATOR,INVERTED/S", "constructive solid geometry");
        add("LOADOBJ", "NAME/A,POS,ALIGN,SCALE,ACTOR,SURFACE", [](B& b, const C& c) -> Reply {
            loadObject(b, c);
            return {};
        });
    }

    // Commands for actors and their keyframes.
    static void addActorCommands(Adder& add) {
        add("NEWACTOR", "NAME/A,POS,ALIGN,SIZE", [](B& b, const C& c) -> Reply {
            Actor a;
            a.name = c.text("NAME");
            a.position.push_back({0, 0, c.vector("POS", glm::vec3(0.0f)), false});
            a.alignment.push_back({0, 0, c.vector("ALIGN", glm::vec3(0.0f)), false});
            a.size.push_back({0, 0, axisSize(c, "SIZE", glm::vec3(1.0f)), false});
            b.scene_.actors.push_back(std::move(a));
            uint32_t index = static_cast<uint32_t>(b.scene_.actors.size() - 1);
            b.actorNames_[b.scene_.actors.back().name] = index;
            b.currentActor_ = index;
            b.sceneChanged_ = true;
            return {};
        });
        add("POSITION", "FROM/A,TO/A,POS/A,TYPE",
            [](B& b, const C& c) { return keyframe(b, c, &Actor::position, "POS"); });
        add("ALIGNMENT", "FROM/A,TO/A,ALIGN/A,TYPE",
            [](B& b, const C& c) { return keyframe(b, c, &Actor::alignment, "ALIGN"); });
        add("SIZE", "FROM/A,TO/A,SIZE/A,TYPE",
            [](B& b, const C& c) { return keyframe(b, c, &Actor::size, "SIZE"); });
    }

    static std::vector<B::Handler> make() {
        std::vector<B::Handler> t;
        Adder add{t};
        addPictureCommands(add);
        addJobCommands(add);
        addLightCommands(add);
        addSurfaceCommands(add);
        addObjectCommands(add);
        addActorCommands(add);
        return t;
    }

    static const std::vector<B::Handler>& table() {
        static const std::vector<B::Handler> t = make();
        return t;
    }
};

SceneBuilder::SceneBuilder(DiagnosticEngine& diags, BuilderOptions options)
    : diags_(diags), options_(std::move(options)) {
    resetAll();
}

std::vector<std::string> SceneBuilder::commandNames() {
    std::vector<std::string> names;
    for (const Handler& h : CommandTable::table()) names.push_back(h.name);
    return names;
}

void SceneBuilder::resetAll() {
    scene_ = Scene{};
    sceneChanged_ = true;
    lastSnapshot_.reset();
    surfaceNames_.clear();
    currentSurface_.reset();
    actorNames_.clear();
    currentActor_.reset();
    settings_ = Job{};
    octreeDepth_ = 3;
    octreeDepthGiven_ = false;
    minObjects_ = 3;
    hyperstep_ = 0.1f;
    brushPath_.clear();
    texturePath_.clear();
    objectPath_.clear();
    lastJob_.reset();
}

uint32_t SceneBuilder::snapshot() {
    const Scene* last = lastSnapshot_ ? &program_.scenes[*lastSnapshot_] : nullptr;
    bool sameOctree = last && last->octreeDepth == octreeDepth_ &&
                      last->octreeDepthGiven == octreeDepthGiven_ &&
                      last->minObjects == minObjects_;
    if (!sceneChanged_ && sameOctree) return *lastSnapshot_;
    Scene s = scene_;
    s.octreeDepth = octreeDepth_;
    s.octreeDepthGiven = octreeDepthGiven_;
    s.minObjects = minObjects_;
    program_.scenes.push_back(std::move(s));
    lastSnapshot_ = static_cast<uint32_t>(program_.scenes.size() - 1);
    sceneChanged_ = false;
    return *lastSnapshot_;
}

Reply SceneBuilder::send(const Command& command) {
    auto located = [&](uint32_t offset, uint32_t length) {
        if (command.columnsExact)
            return command.where.shifted(offset, std::max<uint32_t>(length, 1));
        return command.where;
    };
    auto report = [&](const ArgError& e, bool warning = false) {
        std::string message = e.message;
        if (!command.columnsExact) message += "; in command " + quote(command.text);
        Diagnostic d{warning ? Severity::Warning : Severity::Error, e.code,
                     located(e.offset, e.length), message};
        diags_.report(std::move(d));
    };
    auto failed = [&](const ArgError& e) {
        report(e);
        return Reply{e.code != 0 ? e.code : err::kSyntax, "", true};
    };

    if (quit_) return failed({"command after QUIT", 0, 0, 0});

    auto split = splitItems(command.text);
    if (auto* e = std::get_if<ArgError>(&split)) return failed(*e);
    auto& items = std::get<std::vector<ArgItem>>(split);
    if (items.empty()) return {};

    std::string word = upper(items.front().text);
    const Handler* handler = nullptr;
    for (const Handler& h : CommandTable::table())
        if (word == h.name) handler = &h;
    if (!handler) {
        std::string message = "unknown command " + quote(items.front().text);
        if (word == "DISPLAY") message += " (documented, but never part of a released RayStorm)";
        if (word == "INCLUDE" || word == "INCLUDEPATH")
            message +=
                " (INCLUDE belongs to the plain command form, not to commands sent from REXX)";
        return failed({message, err::kUnknownCommand, items.front().offset, items.front().length});
    }

    std::vector<ArgItem> args(items.begin() + 1, items.end());
    auto matched = matchTemplate(handler->parsed, args, static_cast<uint32_t>(command.text.size()));
    if (auto* e = std::get_if<ArgError>(&matched)) {
        ArgError withName = *e;
        withName.message = std::string(handler->name) + ": " + e->message;
        if (handler->parsed.empty() && !args.empty())
            withName.message = std::string(handler->name) + " takes no arguments";
        return failed(withName);
    }
    const Arguments& arguments = std::get<Arguments>(matched);
    try {
        Context context(arguments, command.where);
        Reply reply = handler->run(*this, context);
        for (ArgError w : context.warnings()) {
            w.message = std::string(handler->name) + ": " + w.message;
            w.offset = items.front().offset, w.length = items.front().length;
            report(w, true);
        }
        return reply;
    } catch (const CommandFailure& f) {
        ArgError e = f.error;
        if (e.length == 0) e.offset = items.front().offset, e.length = items.front().length;
        e.message = std::string(handler->name) + ": " + e.message;
        return failed(e);
    }
}

void SceneBuilder::noteDependency(const std::string& path) {
    auto& deps = program_.dependencies;
    if (std::find(deps.begin(), deps.end(), path) == deps.end()) deps.push_back(path);
}

Program SceneBuilder::finish() {
    return std::move(program_);
}

} // namespace rs::scene
