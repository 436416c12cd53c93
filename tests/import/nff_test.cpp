// NFF: the Standard Procedural Databases with the object counts their generators imply, the
// other NFF files in shared/data/nff, and the format's details.
#include "base/error_codes.h"
#include "import/triangulate.h"
#include "math/align.h"
#include "prerequisites.h"
#include "test_support.h"

#include <cmath>
#include <string>

namespace rs::import::test {
namespace {

std::vector<uint8_t> text(const std::string& s) {
    return std::vector<uint8_t>(s.begin(), s.end());
}

Expected<ImportedObject> loadText(const std::string& s, const Placement& p = {}) {
    return importBytes(text(s), "test.nff", p);
}

// What each SPD generator (erich666/StandardProceduralDatabases, src/*.c) writes at size
// factor n, worked out from the generator:
//   balls  (sphereflake): each sphere sprouts 9 children to depth n, so Σ_{i=0..n} 9^i
//          spheres; one floor square (2 triangles); 3 lights.
//   gears: n³ gears, each two 144-vertex concave faces (142 triangles each) and 4·36 = 144
//          tooth-side rectangles (2 each); one ground square; 5 lights.
//   mount: the fractal splits the square 4^n ways into 2 triangles each → 2·4^n; 4 glass
//          spheres; 1 light.
//   rings: n layers of a pyramid, Σ k² = n(n+1)(2n+1)/6 objects of 30 cylinders + 30 spheres
//          → 5n(n+1)(2n+1) each; cylinders here are 16 quads = 32 triangles; one wall square;
//          3 lights.
//   teapot: 32 Bézier patches on an n×n grid, 2 triangles per cell, minus the 8n degenerate
//          ones at the lid and bottom cusps (the generator drops them) → 64n² − 8n `pp`
//          triangles; an n×n checkerboard of squares (2n² triangles); 2 lights.
//   tetra: Sierpinski recursion to depth n, 4^(n−1) tetrahedra of 4 faces → 4^n; 1 light.
//   tree:  a binary tree of depth n, 2^(n+1) − 1 branches, each a cone (32 triangles here)
//          and a sphere; one field square; 7 lights.
// The default size factors are balls 4, gears 4, mount 6, rings 7, teapot 6, tetra 6,
// tree 11; spd_small/ uses 2 for all.
struct SpdExpect {
    size_t spheres, triangles, lights;
};

size_t ipow(size_t b, int e) {
    size_t r = 1;
    while (e-- > 0) r *= b;
    return r;
}

SpdExpect spdExpect(const std::string& name, int n) {
    constexpr size_t cyl = 32;
    if (name == "balls") {
        size_t s = 0;
        for (int i = 0; i <= n; ++i) s += ipow(9, i);
        return {s, 2, 3};
    }
    if (name == "gears") return {0, 2 + ipow(n, 3) * (2 * 142 + 144 * 2), 5};
    if (name == "mount") return {4, 2 * ipow(4, n), 1};
    if (name == "rings") {
        size_t k = 5 * size_t(n) * (n + 1) * (2 * n + 1);
        return {k, k * cyl + 2, 3};
    }
    if (name == "teapot") return {0, 64 * ipow(n, 2) - 8 * n + 2 * ipow(n, 2), 2};
    if (name == "tetra") return {0, ipow(4, n), 1};
    if (name == "tree") {
        size_t k = ipow(2, n + 1) - 1;
        return {k, k * cyl + 2, 7};
    }
    return {};
}

void checkSpd(const std::string& relative, const std::string& name, int sizeFactor) {
    auto bytes = readBytes(sharedPath(relative));
    if (!bytes) RS_SKIP_MISSING("shared test data missing: " << sharedPath(relative));
    auto r = importBytes(*bytes, relative);
    ASSERT_TRUE(r) << r.error().message;
    SpdExpect e = spdExpect(name, sizeFactor);
    EXPECT_EQ(r->format, "NFF");
    EXPECT_EQ(r->spheres.size(), e.spheres) << relative;
    size_t triangles = 0, dropped = 0;
    for (const Mesh& m : r->meshes) triangles += m.triangles.size(), dropped += m.degenerateDropped;
    EXPECT_EQ(triangles + dropped, e.triangles) << relative;
    EXPECT_EQ(dropped, 0u) << relative;
    EXPECT_EQ(r->lights.size(), e.lights) << relative;
    ASSERT_TRUE(r->camera) << relative;
    EXPECT_FLOAT_EQ(r->camera->angleDegrees, 45.0f);
    EXPECT_EQ(r->camera->width, 512u);
    EXPECT_EQ(r->camera->height, 512u);
    ASSERT_TRUE(r->background) << relative;
    EXPECT_NEAR(r->background->x, 0.078f, 1e-6f);
    EXPECT_NEAR(r->background->y, 0.361f, 1e-6f);
    EXPECT_NEAR(r->background->z, 0.753f, 1e-6f);
    EXPECT_TRUE(r->warnings.empty()) << relative << ": " << r->warnings.front();
}

const std::pair<const char*, int> kSpd[] = {{"balls", 4},  {"gears", 4}, {"mount", 6}, {"rings", 7},
                                            {"teapot", 6}, {"tetra", 6}, {"tree", 11}};

TEST(NffSpd, SmallDatabasesAtSizeFactor2) {
    for (const auto& [name, n] : kSpd) {
        SCOPED_TRACE(name);
        checkSpd(std::string("data/nff/spd_small/") + name + "_s2.nff", name, 2);
    }
}

TEST(NffSpd, DefaultDatabases) {
    for (const auto& [name, n] : kSpd) {
        SCOPED_TRACE(name);
        checkSpd(std::string("data/nff/spd/") + name + ".nff", name, n);
    }
}

TEST(NffSpd, SurfacesFollowTheFillColours) {
    RS_READ_SHARED_OR_SKIP(bytes, "data/nff/spd_small/rings_s2.nff");
    auto r = importBytes(bytes, "rings_s2.nff");
    ASSERT_TRUE(r) << r.error().message;
    // One white wall plus six ring colours; the 31 `f` lines repeat them.
    EXPECT_EQ(r->surfaces.size(), 7u);
    // `f 1 1 1 1 0 100000 0 0`: the wall, diffuse 1, no reflection, ior 0 read as 1.
    const SurfaceAttributes& wall = r->surfaces[0].attributes;
    EXPECT_EQ(wall.diffuse, glm::vec3(1.0f));
    EXPECT_EQ(wall.reflect, glm::vec3(0.0f));
    EXPECT_FLOAT_EQ(wall.refexp, 100000.0f);
    EXPECT_FLOAT_EQ(wall.refrindex, 1.0f);
}

TEST(NffSpd, MaterialMapping) {
    auto r = loadText("f 1 0.5 0.25 0.8 0.3 37 0.4 1.5\ns 0 0 0 1\n");
    ASSERT_TRUE(r) << r.error().message;
    ASSERT_EQ(r->surfaces.size(), 1u);
    const SurfaceAttributes& a = r->surfaces[0].attributes;
    EXPECT_FLOAT_EQ(a.diffuse.y, 0.4f);
    EXPECT_EQ(a.ambient, a.diffuse);
    EXPECT_FLOAT_EQ(a.specular.x, 0.3f);
    EXPECT_FLOAT_EQ(a.reflect.z, 0.3f);
    EXPECT_FLOAT_EQ(a.refexp, 37.0f);
    EXPECT_FLOAT_EQ(a.transpar.x, 0.4f);
    EXPECT_FLOAT_EQ(a.refrindex, 1.5f);
    EXPECT_EQ(r->spheres[0].surface, 0u);
}

// The picture from the file's own camera must not be mirrored: a point to the right of the
// view in NFF's right-handed frame (direction × up) lands on the right of RayStorm's image
// (−I with I = d̂ × up; docs/shading.md, "Camera"), and "up" stays up.
TEST(NffSpd, HandednessKeepsThePictureUnmirrored) {
    RS_READ_SHARED_OR_SKIP(bytes, "data/nff/spd_small/balls_s2.nff");
    auto r = importBytes(bytes, "balls_s2.nff");
    ASSERT_TRUE(r) << r.error().message;
    const Camera& cam = *r->camera;
    // from 2.1 1.3 1.7, up 0 0 1 in the file.
    EXPECT_EQ(cam.from, glm::vec3(2.1f, 1.7f, 1.3f));
    EXPECT_EQ(cam.up, glm::vec3(0, 1, 0));
    const glm::dvec3 fromN(2.1, 1.3, 1.7), atN(0, 0, 0), upN(0, 0, 1);
    glm::dvec3 dirN = glm::normalize(atN - fromN);
    glm::dvec3 rightN = glm::normalize(glm::cross(dirN, upN));
    glm::dvec3 probeN = atN + rightN + 0.5 * upN;
    auto swap = [](const glm::dvec3& v) { return glm::dvec3(v.x, v.z, v.y); };
    glm::dvec3 probe = swap(probeN);
    glm::dvec3 from(cam.from), at(cam.at), up(cam.up);
    glm::dvec3 d = glm::normalize(at - from);
    glm::dvec3 I = glm::normalize(glm::cross(d, up)), J = glm::normalize(glm::cross(I, d));
    EXPECT_GT(glm::dot(probe - from, -I), 0.5) << "right stays right";
    EXPECT_GT(glm::dot(probe - from, J), 0.2) << "up stays up";
    // The floor square faces up (its front is +z in the file, +y here).
    const Mesh& m = r->meshes.at(0);
    for (const Triangle& t : m.triangles) EXPECT_GT(faceNormal(m, t).y, 0);
}

TEST(NffFiles, OtherNffFiles) {
    struct Case {
        const char* file;
        size_t spheres, triangles;
        bool camera;
    };
    const Case cases[] = {
        {"WithCamera.nff", 3, 2, true},
        {"spheres.nff", 4, 0, false},
        {"cone.nff", 2, 32 + 16, false},
        {"ManyEarthsNotJustOne.nff", 10, 0, true},
        {"mfandre_sombrero.nff", 0, 1922, true},
        {"mfandre_shells_fp.nff", 721, 0, true},
        {"mason_refract.nff", 0, 552 + 9 * 2, true},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.file);
        auto bytes = readBytes(sharedPath(std::string("data/nff/") + c.file));
        if (!bytes) RS_SKIP_MISSING("shared test data missing: data/nff/" << c.file);
        auto r = importBytes(*bytes, c.file);
        ASSERT_TRUE(r) << r.error().message;
        EXPECT_EQ(r->spheres.size(), c.spheres);
        size_t triangles = 0;
        for (const Mesh& m : r->meshes) triangles += m.triangles.size() + m.degenerateDropped;
        EXPECT_EQ(triangles, c.triangles);
        EXPECT_EQ(r->camera.has_value(), c.camera);
    }
}

TEST(NffFiles, Sense8DialectIsRejected) {
    for (const char* file : {"sense8_HOME4.NFF", "sense8_cokecan.nff", "sense8_teapot.nff"}) {
        auto bytes = readBytes(sharedPath(std::string("data/nff/") + file));
        if (!bytes) RS_SKIP_MISSING("shared test data missing: data/nff/" << file);
        auto r = importBytes(*bytes, file);
        ASSERT_FALSE(r) << file;
        EXPECT_EQ(r.error().code, err::kObjectRead);
        EXPECT_EQ(r.error().message.rfind(std::string(file) + ":1:1: NFF: ", 0), 0u)
            << r.error().message;
        EXPECT_NE(r.error().message.find("Sense8"), std::string::npos);
    }
}

TEST(NffFiles, ExtensionsWarn) {
    RS_READ_SHARED_OR_SKIP(bytes, "data/nff/spheres.nff");
    auto r = importBytes(bytes, "spheres.nff");
    ASSERT_TRUE(r) << r.error().message;
    std::string all;
    for (const std::string& w : r->warnings) all += w + "\n";
    EXPECT_NE(all.find("tess"), std::string::npos) << all;
    EXPECT_NE(all.find("'f' without T or ior"), std::string::npos) << all;
    EXPECT_NE(all.find("after 's'"), std::string::npos) << all;
    // The first sphere comes before any `f`: RayStorm's default surface.
    EXPECT_EQ(r->surfaces[r->spheres[0].surface].name, "default");
}

void expectError(const std::string& source, const std::string& where, const std::string& what) {
    auto r = loadText(source);
    ASSERT_FALSE(r) << source;
    EXPECT_EQ(r.error().code, err::kObjectRead);
    EXPECT_EQ(r.error().message.rfind("test.nff:" + where + ": NFF: ", 0), 0u) << r.error().message;
    EXPECT_NE(r.error().message.find(what), std::string::npos) << r.error().message;
}

TEST(NffErrors, LocatedByLineAndColumn) {
    expectError("p 3\n1 2 3\n4 five 6\n7 8 9\n", "3:3", "'five'");
    expectError("s 0 0 0 nan\n", "1:9", "finite");
    expectError("s 0 0 0 inf\n", "1:9", "finite");
    expectError("s 0 0 0 1e39\n", "1:9", "finite");
    expectError("# comment\nb 0 0 0\n  q 1 2 3\n", "3:3", "unknown NFF entity 'q'");
    expectError("p 3\n1 2 3\n4 5 6\n", "1:3", "more than the rest of the file");
    expectError("p 3\n1 2 3\n4 5 6\n70 80\n", "5:1", "file ends");
    expectError("p 2\n1 2 3\n4 5 6\n", "1:3", "at least 3");
    expectError("p 99999999999\n1 2 3\n", "1:3", "more than the rest of the file");
    expectError("pp -3\n", "1:4", "whole number");
    expectError("s 0 0 0 -1\n", "1:1", "positive");
    expectError("c\n0 0 0 1\n0 0 0 1\n", "1:1", "same point");
    expectError("c\n0 0 0 1\n0 0 1 -1\n", "1:1", "same sign");
    expectError("v\nfrom 0 0 0\nat 0 0 1\nangle 45\n", "1:1", "'up'");
    expectError("f 1 1 1\n", "1:1", "at least");
    expectError("l 1 2\n", "2:1", "file ends");
}

TEST(NffGeometry, ConcavePolygonIsEarClipped) {
    // An L in the z = 0 plane, counter-clockwise seen from +z; area 3.
    auto r = loadText("p 6\n0 0 0\n2 0 0\n2 1 0\n1 1 0\n1 2 0\n0 2 0\n");
    ASSERT_TRUE(r) << r.error().message;
    const Mesh& m = r->meshes.at(0);
    ASSERT_EQ(m.triangles.size(), 4u);
    double area = 0;
    for (const Triangle& t : m.triangles) {
        glm::dvec3 n = faceNormal(m, t);
        EXPECT_GT(n.y, 0) << "front (+z in the file) is +y in the world";
        area += glm::length(n) / 2;
    }
    EXPECT_NEAR(area, 3.0, 1e-9);
}

TEST(NffGeometry, TriangulateKeepsAreaOfAGearLikeStar) {
    std::vector<glm::dvec3> star;
    for (int i = 0; i < 72; ++i) {
        double a = 2 * M_PI * i / 72, r = i % 2 ? 1.0 : 0.6;
        star.push_back({r * std::cos(a), r * std::sin(a), 0});
    }
    auto tris = triangulate(star, polygonNormal(star));
    ASSERT_EQ(tris.size(), 70u);
    double area = 0;
    for (const auto& t : tris) {
        glm::dvec3 n = glm::cross(star[t[1]] - star[t[0]], star[t[2]] - star[t[0]]);
        EXPECT_GT(n.z, 0);
        area += n.z / 2;
    }
    EXPECT_NEAR(area, glm::length(polygonNormal(star)) / 2, 1e-9);
}

TEST(NffGeometry, CylinderConeAndPatch) {
    auto r = loadText("c\n0 0 0 1\n0 0 2 1\nc\n5 0 0 1\n5 0 3 0\nc\n9 0 0 -1\n9 0 1 -1\n"
                      "pp 3\n0 0 0 0 0 1\n1 0 0 0 0 1\n0 1 0 0 0 1\n");
    ASSERT_TRUE(r) << r.error().message;
    const Mesh& m = r->meshes.at(0);
    EXPECT_EQ(m.triangles.size(), 32u + 16u + 32u + 1u);
    ASSERT_EQ(m.normals.size(), m.vertices.size());
    for (size_t i = 0; i < m.triangles.size(); ++i) {
        const Triangle& t = m.triangles[i];
        EXPECT_TRUE(t.smooth);
        glm::dvec3 n = faceNormal(m, t), c = faceCentroid(m, t);
        glm::dvec3 axis = i < 32   ? glm::dvec3(0, 0, 0)
                          : i < 48 ? glm::dvec3(5, 0, 0)
                                   : glm::dvec3(9, 0, 0);
        glm::dvec3 radial(c.x - axis.x, 0, c.z - axis.z);
        if (i < 48) {
            EXPECT_GT(glm::dot(n, radial), 0) << "outside is the front, triangle " << i;
            for (uint32_t v : t.v) EXPECT_GT(glm::dot(glm::dvec3(m.normals[v]), radial), 0);
        } else if (i < 80) {
            EXPECT_LT(glm::dot(n, radial), 0) << "negative radii: inside is the front " << i;
        } else {
            EXPECT_GT(n.y, 0);
            for (uint32_t v : t.v) EXPECT_EQ(m.normals[v], glm::vec3(0, 1, 0));
        }
    }
}

TEST(NffGeometry, PlacementAppliesToEverything) {
    Placement p;
    p.pos = {1, 2, 3};
    p.alignDegrees = {0, 90, 0};
    p.scale = {2, 2, 2};
    auto r = loadText("v\nfrom 0 -5 0\nat 0 0 0\nup 0 0 1\nangle 30\nhither 1\nresolution 64 32\n"
                      "l 1 0 0\ns 1 0 0 0.5\n",
                      p);
    ASSERT_TRUE(r) << r.error().message;
    const glm::dmat3 rt = glm::transpose(alignRotation(p.alignDegrees));
    auto place = [&](glm::dvec3 nffPoint) {
        glm::dvec3 x(nffPoint.x, nffPoint.z, nffPoint.y);
        return glm::vec3(p.scale * (rt * x) + p.pos);
    };
    auto near = [](glm::vec3 a, glm::vec3 b) { return glm::length(a - b) < 1e-5f; };
    EXPECT_TRUE(near(r->spheres.at(0).center, place({1, 0, 0})));
    EXPECT_FLOAT_EQ(r->spheres[0].radius, 1.0f);
    EXPECT_TRUE(near(r->lights.at(0).position, place({1, 0, 0})));
    EXPECT_TRUE(near(r->camera->from, place({0, -5, 0})));
    EXPECT_EQ(r->camera->width, 64u);
    EXPECT_EQ(r->camera->height, 32u);
    EXPECT_FLOAT_EQ(r->camera->angleDegrees, 30.0f);
}

} // namespace
} // namespace rs::import::test
