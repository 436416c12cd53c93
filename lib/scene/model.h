// scene: the scene model. The builder fills it from the command stream; the scene file
// writer turns it into the compiled file. Everything is in world coordinates, colours are
// internal floats (1.0 = byte 255), defaults are RayStorm's (docs/language.md, "Commands").
#pragma once

#include "image/image.h"
#include "schema/vocabulary.h"
#include "texture/brush.h"
#include "texture/texture.h"

#include <array>
#include <cstdint>
#include <glm/vec3.hpp>
#include <optional>
#include <string>
#include <vector>

namespace rs::scene {

using Color = glm::vec3;

// An actor (NEWACTOR): three tracks of keys, each starting with the initial value over
// [0, 0]. Things bound to it name it by its index in Scene::actors.
struct Keyframe {
    float from = 0.0f, to = 0.0f;
    glm::vec3 value{0.0f};
    bool spline = false;
};

struct Actor {
    std::string name;
    std::vector<Keyframe> position, alignment, size;
};

// An Imagine texture on a surface (IMTEXTURE), with its parameters already completed by the
// texture's defaults; it moves with its actor, if it has one.
struct Texture {
    texture::Kind kind = texture::Kind::Checker;
    texture::Parameters parameters{};
    texture::TextureAxes axes;
    std::optional<uint32_t> actor;
};

// An image map on a surface (BRUSH); `picture` indexes Program::pictures.
struct Brush {
    uint32_t picture = 0;
    texture::Brush mapping;
    std::optional<uint32_t> actor;
};

// A picture rsc read (brush, backdrop, reflection map), embedded once per file.
struct Picture {
    std::string path; // where it was found
    uint32_t width = 0, height = 0, channels = 3;
    std::vector<uint8_t> pixels; // rows top to bottom, straight alpha
};

// A surface: its attributes (schema/vocabulary.h: every attribute, its default and its limit),
// its name, and what changes it per hit.
struct Surface : vocabulary::SurfaceAttributes {
    std::string name;
    // Applied at every hit: the brushes in definition order, then the textures.
    std::vector<Brush> brushes;
    std::vector<Texture> textures;
};

struct Sphere {
    glm::vec3 center{0.0f};
    float radius = 1.0f;
    uint32_t surface = 0;
};

struct Plane {
    glm::vec3 point{0.0f};
    glm::vec3 normal{0.0f, 1.0f, 0.0f}; // unit length
    uint32_t surface = 0;
    std::optional<uint32_t> actor;
};

// A triangle of a group: indices into the group's vertices (and normals when smooth).
struct Triangle {
    std::array<uint32_t, 3> v{};
    uint32_t surface = 0;
    bool smooth = false;
};

// Bounded geometry that shares one octree: the static group, or all the geometry one actor
// moves (its octree is built at time 0 and moves with the actor, so no frame rebuilds it).
struct Group {
    std::optional<uint32_t> actor;
    std::vector<Sphere> spheres;
    std::vector<glm::vec3> vertices;
    std::vector<glm::vec3> normals; // one per vertex (unused entries are zero)
    std::vector<Triangle> triangles;
};

enum class LightKind { Point, Spot, Directional };

struct Light {
    LightKind kind = LightKind::Point;
    glm::vec3 position{0.0f};
    Color color{1.0f};
    float size = 0.0f;
    bool shadow = false;
    float falloff = 0.0f;
    glm::vec3 lookpoint{0.0f, 0.0f, 1.0f};
    // The original keeps 45° converted to radians when ANGLE is omitted and compares it as a
    // cosine: the effective default cone is arccos(0.7854) ≈ 38.24° (docs/compatibility.md).
    float cosAngle = 0.7854f;
    float falloffRadius = 1.0f;
    glm::vec3 direction{0.0f, 0.0f, 1.0f};
    std::optional<uint32_t> actor;     // moves the light
    std::optional<uint32_t> lookActor; // moves a spot light's look point
};

// Everything a STARTRENDER renders except the settings: what CLEANUP throws away.
struct Scene {
    std::vector<Surface> surfaces;
    std::vector<Light> lights; // definition order
    std::vector<Plane> planes;
    Group group;                    // geometry no actor moves
    std::vector<Group> actorGroups; // one per actor that moves geometry
    std::vector<Actor> actors;
    // STARTRENDER DEPTH caps the octree when the script gave it; otherwise the compiler chooses.
    uint32_t octreeDepth = 3;
    bool octreeDepthGiven = false;
    uint32_t minObjects = 3;
};

struct Camera {
    glm::vec3 position{0.0f, 0.0f, -10.0f};
    glm::vec3 viewpoint{0.0f};
    glm::vec3 viewup{0.0f, 1.0f, 0.0f};
    float fovX = 45.0f;
    float fovY = 45.0f;
    float focalDistance = 1.0f;
    float aperture = 0.0f;
    std::optional<uint32_t> positionActor; // moves the eye
    std::optional<uint32_t> viewActor;     // moves the look-at point
};

struct World {
    Color background{0.0f};
    Color ambient{0.0f};
    bool randomJitter = false;
    float fogLength = 0.0f;
    float fogHeight = 0.0f;
    Color fogColor{1.0f};
    std::optional<uint32_t> backdrop;      // a picture, scaled to the resolution
    std::optional<uint32_t> reflectionMap; // a latitude-longitude picture
};

struct Antialias {
    uint32_t samples = 1;
    float filterWidth = 1.3f;
    Color contrast{51.0f / 255.0f, 38.0f / 255.0f, 76.0f / 255.0f};
};

struct Output {
    std::string name;
    ImageFormat format = ImageFormat::Ilbm;
};

// One STARTRENDER.
struct Job {
    uint32_t scene = 0;
    uint32_t width = 128;
    uint32_t height = 128;
    Camera camera;
    World world;
    Antialias antialias;
    uint32_t distribSamples = 1;
    uint32_t distribSoftShadow = 1;
    bool adaptiveSoftShadow = false; // DISTRIB ... ADAPTIVE
    bool quick = false;
    float timeFrom = 0.0f;
    float timeTo = 0.0f;
    // Inclusive rectangle, top-left origin, clamped to the image.
    uint32_t left = 0, top = 0, right = 0, bottom = 0;
    float hyperstep = 0.1f;
    std::vector<Output> outputs;
    uint32_t sourceLine = 0;
};

// What a script compiles to.
struct Program {
    std::string source;
    std::vector<Scene> scenes;
    std::vector<Job> jobs;
    std::vector<Picture> pictures;
    // Every file the compile read besides the script itself, in the order first read.
    std::vector<std::string> dependencies;
};

} // namespace rs::scene
