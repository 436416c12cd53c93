// import: reads the object files LOADOBJ names (Imagine TDDD, 3D Studio .3ds, Haines NFF) into an
// importer-neutral ImportedObject that is already placed in RayStorm's world (docs/objects.md). It
// owns no scene state; the scene builder translates the result into the scene model (surfaces,
// triangles, spheres, planes) and raises RayStorm's warnings and errors.
//
// World conventions. RayStorm's world is left-handed, +x right, +y up, +z away from the viewer
// (docs/language.md, "Coordinates"). Every point, direction and size below is in that world, after
// the LOADOBJ placement:
//   * TDDD: file (x, y, z) becomes (x, z, y) (Imagine is z-up); points are placed by
//     world = s ⊙ (Rᵀ·(x − F)) + s ⊙ F + p, where R = alignRotation(ALIGN) (lib/math/align.h),
//     s = SCALE, p = POS and F = the first POSI of the file (the pivot; docs/objects.md,
//     "Placement").
//   * 3DS: no axis swap, no pivot: world = s ⊙ (Rᵀ·x) + p.
//   * NFF: right-handed; (x, y, z) becomes (x, z, y) like TDDD (a mirror, so the SPD scenes,
//     which are z-up and right-handed, look from their own camera as in their reference
//     renders), then placed like 3DS. Camera and lights are placed the same way.
// Directions (axes, normals) are rotated by Rᵀ; normals use the inverse transpose of the
// placement so non-uniform SCALE keeps them perpendicular.
//
// Triangle winding: for TDDD and NFF, (v1 − v0) × (v2 − v0) points to the outside / front side of
// the file's surface in world coordinates. For 3DS the vertex order is (a, c, b) as the original
// loader stored it (docs/objects.md, "Placement"); with no axis swap this points that cross product
// to the back side. RayStorm shades both sides, so only code that relies on the sense cares.
#pragma once

#include "base/expected.h"
#include "schema/vocabulary.h"

#include <array>
#include <cstdint>
#include <glm/glm.hpp>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace rs::import {

// LOADOBJ POS, ALIGN (degrees) and SCALE.
struct Placement {
    glm::dvec3 pos{0.0};
    glm::dvec3 alignDegrees{0.0};
    glm::dvec3 scale{1.0};
};

// RayStorm's surface model with its defaults, the one every stage shares (schema/vocabulary.h).
using vocabulary::SurfaceAttributes;

// An Imagine texture from a TDDD TXT3/TXT4 chunk. `file` is the texture name with ".itx"
// appended unless it already ends in it (the original always appended; Imagine names in the
// wild carry the extension already). Axes are unit directions in the world, `size` the axis
// lengths (file SIZE, y/z swapped, times SCALE).
struct TextureRef {
    std::string file;
    uint16_t flags = 0;
    std::array<float, 16> params{};
    glm::vec3 pos{0.0f};
    glm::vec3 xAxis{1, 0, 0}, yAxis{0, 1, 0}, zAxis{0, 0, 1};
    glm::vec3 size{1.0f};
};

// What a brush sample changes (docs/textures.md, "Brushes (BRUSH)"). Reflection is Imagine's
// environment-reflection brush (TDDD type 4); the original kept it internally but the renderer
// gives it no meaning the script can reach, so the scene builder should warn and skip it.
enum class BrushType { Color, Reflect, Filter, Altitude, Specular, Reflection };
enum class BrushWrap { Flat, WrapX, WrapY, WrapXY };

// An image map from a TDDD BRS3/BRS4 chunk, mapped to RayStorm's brush model (docs/objects.md,
// "Surfaces"). Decisions (the original mixes up its two words; we implement the intended meaning,
// docs/compatibility.md): `type` comes from the type word; `wrap`, `repeat` and `mirror` from the
// wrap word (bit 0 WrapX, bit 1 WrapY, both WrapXY, bit 3 repeat, bit 4 mirror); the axis treatment
// is chosen by the wrap mode. Flat: axes swizzled like AXIS, size halved and the position moved
// from Imagine's corner to the brush centre. Wrapped: axes swizzled like AXIS, then each turned by
// 90° about y, v := (−v.z, v.y, v.x). The raw words are kept for dumps.
struct BrushRef {
    std::string file;
    BrushType type = BrushType::Color;
    BrushWrap wrap = BrushWrap::Flat;
    bool repeat = false, mirror = false;
    uint16_t fileType = 0, fileWrapFlags = 0;
    glm::vec3 pos{0.0f};
    glm::vec3 xAxis{1, 0, 0}, yAxis{0, 1, 0}, zAxis{0, 0, 1};
    glm::vec3 size{1.0f};
};

struct Surface {
    std::string name;
    SurfaceAttributes attributes;
    std::vector<TextureRef> textures;
    std::vector<BrushRef> brushes;
};

// Indices into Mesh::vertices and ImportedObject::surfaces. smooth ⇒ interpolate
// Mesh::normals[v[i]]; otherwise the triangle is flat.
struct Triangle {
    uint32_t v[3];
    uint32_t surface;
    bool smooth;
};

// A triangle mesh with a shared vertex array. vertices[0 .. sourcePoints) are the file's points
// in file order (placed); further vertices are copies of a point that needs a second normal
// (a crease between smoothing regions). `normals` is empty when no triangle is smooth, else one
// unit normal per vertex. Degenerate triangles (repeated or collinear points, zero area after
// placement) are left out and counted; the scene builder warns with RayStorm's number 4.
struct Mesh {
    std::string name;
    std::vector<glm::vec3> vertices;
    std::vector<glm::vec3> normals;
    std::vector<Triangle> triangles;
    uint32_t sourcePoints = 0;
    uint32_t degenerateDropped = 0;
};

struct Sphere {
    glm::vec3 center;
    float radius;
    uint32_t surface;
};

// An infinite plane; `normal` is a unit vector.
struct Plane {
    glm::vec3 point;
    glm::vec3 normal;
    uint32_t surface;
};

// An NFF point light.
struct Light {
    glm::vec3 position;
    glm::vec3 color{1.0f};
};

// An NFF viewpoint. angleDegrees is NFF's full field of view (the same both ways, square
// pixels); `up` is a direction (not normalised, as given).
struct Camera {
    glm::vec3 from, at, up;
    float angleDegrees = 45.0f, hither = 1.0f;
    uint32_t width = 512, height = 512;
};

// One object of the file: a TDDD DESC (parent = index of the enclosing DESC, -1 at top level) or
// a 3DS named object (parent -1: the keyframer hierarchy is not read, see importObject). The
// position is placed like a mesh point, the axes are unit directions rotated like the geometry,
// the size is the file's size (y/z swapped for TDDD) times SCALE.
struct ObjectNode {
    std::string name;
    int parent = -1;
    int shape = 2; // TDDD SHP2 shape (0 sphere, 2 axis/mesh, 5 ground); 2 for 3DS
    int mesh = -1; // index into ImportedObject::meshes, -1 if the object has none
    glm::vec3 position{0.0f};
    glm::vec3 xAxis{1, 0, 0}, yAxis{0, 1, 0}, zAxis{0, 0, 1};
    glm::vec3 size{1.0f};
};

struct ImportedObject {
    std::string format; // "TDDD", "3DS", "NFF"
    std::vector<Surface> surfaces;
    std::vector<Mesh> meshes;
    std::vector<Sphere> spheres;
    std::vector<Plane> planes;
    std::vector<Light> lights;
    std::optional<Camera> camera;
    std::optional<glm::vec3> background;
    std::vector<ObjectNode> nodes;
    // Things read but not used, or repaired, each once; the scene builder may print them.
    std::vector<std::string> warnings;
};

enum class Format { Tddd, ThreeDS, Nff };

std::string_view formatName(Format format);

// The format of an object file by its content (never its name): IFF `FORM....TDDD`, 3DS
// `4D 4D` with a plausible length, or NFF text (first token an NFF keyword; Sense8's `nff`
// header counts too, so importObject can reject it with a clear message). Give as many leading
// bytes as you have; a file that is only comments within them is not recognised.
std::optional<Format> detectFormat(std::span<const uint8_t> firstBytes);

// Reads an object file. Errors are located: "<file>: TDDD chunk 'EDGE' at offset 288: ..." for
// the binary formats, "<file>:<line>:<col>: ..." for NFF; code 18 (error reading object) for a
// malformed file, 21 (unknown object format) for one no importer recognises.
//
// Decisions of ours (docs/objects.md; those that differ from the original are in
// docs/compatibility.md; details beside each importer):
//   * TDDD FOGL: the intended value/65536 is used, not the original's float-bit-pattern quirk.
//     An object with fog takes COLR as its transparency colour wherever FOGL stands in the DESC.
//   * TDDD spheres and ground planes get the full placement like mesh points (the original
//     only scaled them); texture positions use the mesh-point pivot F (the original used s ⊙ F;
//     identical when SCALE = 1).
//   * TDDD per-face CLST/RLST/TLST: faces with the same differing values share one surface copy
//     (the original made one copy per face; the rendering is the same).
//   * Smoothing: one normal per crease region at each vertex (TDDD: faces joined across
//     non-sharp edges; 3DS: faces sharing a smoothing-group bit), each face normal counted once.
//   * TDDD axes (node, texture, brush, ground normal) are the file's axis directions with y/z
//     swapped (file y and z axes trading places), rotated like the geometry; the original's
//     "inverted" orientation matrix is its storage convention, not reproduced. A DESC without
//     PRP1 is smooth (Imagine's default).
//   * 3DS colours: the 0011/0010 colour as 3D Studio shows it, not the gamma-corrected
//     0012/0013 copy (lib3ds prefers the latter). Faces without a smoothing group are flat.
//   * 3DS keyframer (B000) is not read: 4110 points are already world coordinates and the
//     keyframer only animates; 4160 matrices are read only for ObjectNode.
//   * NFF: Sense8's dialect is rejected; assimp's extensions (`tess`, texture names after `f`,
//     tessellation numbers after `s`) and `fp` (read as `f`) are accepted with a warning.
Expected<ImportedObject> importObject(std::span<const uint8_t> bytes, std::string_view fileName,
                                      const Placement& placement);

// Reads `path` and imports it (error 17 if it cannot be read).
Expected<ImportedObject> importObjectFile(const std::string& path, const Placement& placement);

} // namespace rs::import
