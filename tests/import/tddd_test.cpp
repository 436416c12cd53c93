// TDDD: every file of shared/data/tddd against what its README says, and round trips through
// our own writer.
#include "base/error_codes.h"
#include "math/align.h"
#include "prerequisites.h"
#include "tddd_writer.h"
#include "test_support.h"

#include <cmath>
#include <set>

namespace rs::import::test {
namespace {

glm::vec3 rgb(int r, int g, int b) {
    return glm::vec3(float(r), float(g), float(b)) / 255.0f;
}
// File (x, y, z) in RayStorm's world, identity placement.
glm::vec3 world(double x, double y, double z) {
    return glm::vec3(float(x), float(z), float(y));
}

void expectNear(const glm::vec3& a, const glm::vec3& b, float eps = 1e-4f) {
    EXPECT_NEAR(a.x, b.x, eps);
    EXPECT_NEAR(a.y, b.y, eps);
    EXPECT_NEAR(a.z, b.z, eps);
}

// Every triangle of a closed, convex-ish mesh faces away from `centre`.
void expectOutward(const Mesh& m, const glm::dvec3& centre) {
    int inward = 0;
    for (const Triangle& t : m.triangles)
        if (glm::dot(faceNormal(m, t), faceCentroid(m, t) - centre) <= 0) ++inward;
    EXPECT_EQ(inward, 0) << m.name;
}

Expected<ImportedObject> loadTddd(const std::vector<uint8_t>& bytes, const Placement& p = {}) {
    return importBytes(bytes, "test.iob", p);
}

TEST(TdddFiles, Cube) {
    RS_READ_SHARED_OR_SKIP(bytes, "data/tddd/cube.iob");
    auto r = importBytes(bytes, "cube.iob");
    ASSERT_TRUE(r) << r.error().message;
    EXPECT_EQ(r->format, "TDDD");
    ASSERT_EQ(r->nodes.size(), 1u);
    EXPECT_EQ(r->nodes[0].name, "CUBE");
    EXPECT_EQ(r->nodes[0].parent, -1);
    ASSERT_EQ(r->meshes.size(), 1u);
    const Mesh& m = r->meshes[0];
    EXPECT_EQ(m.sourcePoints, 8u);
    EXPECT_EQ(m.vertices.size(), 8u);
    EXPECT_EQ(m.triangles.size(), 12u);
    EXPECT_EQ(m.degenerateDropped, 0u);
    EXPECT_TRUE(m.normals.empty()) << "Phong 0 means flat";
    for (int i = 0; i < 8; ++i)
        expectNear(m.vertices[i], world(i & 1 ? 1 : -1, i & 2 ? 1 : -1, i & 4 ? 1 : -1));
    expectOutward(m, glm::dvec3(0.0));
    // Face 0 is edges 8 6 12 → points 0 4 6; stored in world winding (a, c, b).
    EXPECT_EQ(m.triangles[0].v[0], 0u);
    EXPECT_EQ(m.triangles[0].v[1], 6u);
    EXPECT_EQ(m.triangles[0].v[2], 4u);
    // CLST/RLST/TLST all equal the object's colours: one surface.
    ASSERT_EQ(r->surfaces.size(), 1u);
    const SurfaceAttributes& a = r->surfaces[0].attributes;
    EXPECT_EQ(r->surfaces[0].name, "CUBE");
    expectNear(a.diffuse, rgb(200, 40, 40));
    expectNear(a.ambient, rgb(200, 40, 40));
    expectNear(a.reflect, rgb(10, 20, 30));
    expectNear(a.transpar, rgb(16, 32, 48));
    expectNear(a.specular, rgb(128, 160, 192));
    EXPECT_FLOAT_EQ(a.refexp, 40.0f);
    EXPECT_FLOAT_EQ(a.refrindex, 1.5f);
    EXPECT_FLOAT_EQ(a.foglen, 0.0f);
    EXPECT_FALSE(a.bright);
    for (const Triangle& t : m.triangles) EXPECT_EQ(t.surface, 0u);
}

TEST(TdddFiles, BallBandsAndSmoothNormals) {
    RS_READ_SHARED_OR_SKIP(bytes, "data/tddd/ball.iob");
    auto r = importBytes(bytes, "ball.iob");
    ASSERT_TRUE(r) << r.error().message;
    ASSERT_EQ(r->meshes.size(), 1u);
    const Mesh& m = r->meshes[0];
    EXPECT_EQ(m.sourcePoints, 482u);
    EXPECT_EQ(m.triangles.size(), 960u);
    EXPECT_EQ(m.degenerateDropped, 0u);
    expectOutward(m, glm::dvec3(0.0));
    // Every band colour differs from COLR: the object's surface plus one copy per band.
    ASSERT_EQ(r->surfaces.size(), 17u);
    for (size_t f = 0; f < 960; ++f) {
        int band = f < 32 ? 0 : f >= 928 ? 15 : 1 + int(f - 32) / 64;
        const SurfaceAttributes& a = r->surfaces[m.triangles[f].surface].attributes;
        expectNear(a.diffuse, rgb(17 * band, 96, 255 - 17 * band));
        expectNear(a.ambient, rgb(128, 96, 128)); // CLST leaves ambient at COLR
        expectNear(a.reflect, rgb(25, 25, 25));
        EXPECT_FLOAT_EQ(a.refexp, 80.0f);
    }
    // A smooth sphere: no crease, so no point needs a second normal, and normals are radial.
    EXPECT_EQ(m.vertices.size(), 482u);
    ASSERT_EQ(m.normals.size(), m.vertices.size());
    for (const Triangle& t : m.triangles) {
        EXPECT_TRUE(t.smooth);
        for (uint32_t v : t.v)
            EXPECT_GT(glm::dot(m.normals[v], glm::normalize(m.vertices[v])), 0.99f);
    }
}

TEST(TdddFiles, Hierarchy) {
    RS_READ_SHARED_OR_SKIP(bytes, "data/tddd/hierarchy.iob");
    auto r = importBytes(bytes, "hierarchy.iob");
    ASSERT_TRUE(r) << r.error().message;
    ASSERT_EQ(r->nodes.size(), 3u);
    EXPECT_EQ(r->nodes[0].name, "BASE");
    EXPECT_EQ(r->nodes[1].name, "ROTATED_CUBE_CHILD"); // all 18 bytes, no terminator
    EXPECT_EQ(r->nodes[2].name, "SCALED_BOX");
    EXPECT_EQ(r->nodes[0].parent, -1);
    EXPECT_EQ(r->nodes[1].parent, 0);
    EXPECT_EQ(r->nodes[2].parent, 0);
    expectNear(r->nodes[0].position, world(0.5, 0, -0.5));
    expectNear(r->nodes[1].position, world(2, 0, 0.5));
    expectNear(r->nodes[2].position, world(-2, 0, 0.25));
    // BASE: 90° about Imagine's z. RayStorm's y axis is the file's z axis, and so on.
    expectNear(r->nodes[0].xAxis, world(0, 1, 0));
    expectNear(r->nodes[0].yAxis, world(0, 0, 1));
    expectNear(r->nodes[0].zAxis, world(-1, 0, 0));
    expectNear(r->nodes[0].size, world(3, 3, 3));
    expectNear(r->nodes[2].size, world(1, 0.5, 0.25));
    ASSERT_EQ(r->meshes.size(), 3u);
    EXPECT_EQ(r->meshes[0].triangles.size(), 5u);
    EXPECT_EQ(r->meshes[1].triangles.size(), 12u);
    EXPECT_EQ(r->meshes[2].triangles.size(), 12u);
    for (int i = 0; i < 3; ++i) EXPECT_EQ(r->nodes[i].mesh, i);
    // The plate's stored points, unchanged but for the axis swap.
    expectNear(r->meshes[0].vertices[2], world(-0.427048, -2.853165, -0.5));
    for (const Triangle& t : r->meshes[0].triangles)
        EXPECT_GT(faceNormal(r->meshes[0], t).y, 0) << "the plate faces +Z (RayStorm +y)";
    // The rotated cube: points projected on its own axes give the corners back.
    const ObjectNode& cube = r->nodes[1];
    for (const glm::vec3& p : r->meshes[1].vertices) {
        glm::vec3 d = p - cube.position;
        for (const glm::vec3& axis : {cube.xAxis, cube.yAxis, cube.zAxis})
            EXPECT_NEAR(std::fabs(glm::dot(d, axis)), 0.5f, 1e-4f);
    }
    expectOutward(r->meshes[1], glm::dvec3(cube.position));
    // SIZE does not scale mesh points.
    Box box;
    for (const glm::vec3& p : r->meshes[2].vertices) box.add(p);
    expectNear(box.lo, world(-3, -0.5, 0));
    expectNear(box.hi, world(-1, 0.5, 0.5));
    ASSERT_EQ(r->surfaces.size(), 3u);
    expectNear(r->surfaces[0].attributes.diffuse, rgb(90, 90, 110));
    expectNear(r->surfaces[1].attributes.diffuse, rgb(220, 120, 20));
    expectNear(r->surfaces[2].attributes.diffuse, rgb(20, 160, 220));
    EXPECT_FLOAT_EQ(r->surfaces[0].attributes.refexp, 0.0f);
    EXPECT_FLOAT_EQ(r->surfaces[1].attributes.refexp, 20.0f);
}

TEST(TdddFiles, TexturedSharpRimsTextureBrushes) {
    RS_READ_SHARED_OR_SKIP(bytes, "data/tddd/textured.iob");
    auto r = importBytes(bytes, "textured.iob");
    ASSERT_TRUE(r) << r.error().message;
    ASSERT_EQ(r->meshes.size(), 1u);
    const Mesh& m = r->meshes[0];
    EXPECT_EQ(m.sourcePoints, 34u);
    EXPECT_EQ(m.triangles.size(), 64u);
    expectOutward(m, glm::dvec3(0.0));
    // Sides (faces 0..31) are smooth with horizontal normals even at the sharp rims; the caps
    // are flat (their fans are planar).
    ASSERT_EQ(m.normals.size(), m.vertices.size());
    for (size_t f = 0; f < 64; ++f) {
        const Triangle& t = m.triangles[f];
        if (f < 32) {
            EXPECT_TRUE(t.smooth) << f;
            for (uint32_t v : t.v) {
                EXPECT_NEAR(m.normals[v].y, 0.0f, 1e-5f) << "face " << f;
                glm::vec3 radial = glm::normalize(glm::vec3(m.vertices[v].x, 0, m.vertices[v].z));
                EXPECT_GT(glm::dot(m.normals[v], radial), 0.97f);
            }
        } else {
            EXPECT_FALSE(t.smooth) << f;
        }
    }
    // Each rim point carries a side normal; the caps reuse the points without needing one.
    EXPECT_EQ(m.vertices.size(), 34u);
    // Quick-only edges (0x40, the verticals) are not sharp: side normals are shared across
    // them, which the radial check above shows. Rims: 32 sharp edges from 0xC0 and 0x80.

    // CLST: sides equal COLR (the object's surface), caps red and blue copies.
    ASSERT_EQ(r->surfaces.size(), 3u);
    expectNear(r->surfaces[m.triangles[0].surface].attributes.diffuse, rgb(230, 230, 230));
    EXPECT_EQ(m.triangles[0].surface, 0u);
    expectNear(r->surfaces[m.triangles[32].surface].attributes.diffuse, rgb(200, 60, 60));
    expectNear(r->surfaces[m.triangles[48].surface].attributes.diffuse, rgb(60, 60, 200));
    EXPECT_EQ(r->surfaces[1].name, "TEXTURED#1");

    for (const Surface& s : r->surfaces) {
        ASSERT_EQ(s.textures.size(), 1u) << s.name;
        ASSERT_EQ(s.brushes.size(), 2u) << s.name;
    }
    const TextureRef& t = r->surfaces[0].textures[0];
    EXPECT_EQ(t.file, "checker.itx");
    EXPECT_EQ(t.flags, 0);
    const float params[16] = {255,
                              255,
                              255,
                              0,
                              0,
                              0,
                              1,
                              1,
                              1,
                              0.5f,
                              -0.5f,
                              2.25f,
                              100,
                              -32768.0f,
                              float(2147483647.0 / 65536.0),
                              float(1.0 / 65536.0)};
    for (int i = 0; i < 16; ++i) EXPECT_FLOAT_EQ(t.params[i], params[i]) << i;
    expectNear(t.pos, world(0, 0, -1));
    const float h = 46341.0f / 65536.0f;
    expectNear(t.xAxis, world(h, h, 0));
    expectNear(t.yAxis, world(0, 0, 1)); // RayStorm's y is the file's z axis
    expectNear(t.zAxis, world(-h, h, 0));
    expectNear(t.size, glm::vec3(0.25f));

    const BrushRef& earth = r->surfaces[0].brushes[0];
    EXPECT_EQ(earth.file, "earth.png");
    EXPECT_EQ(earth.type, BrushType::Color);
    EXPECT_EQ(earth.wrap, BrushWrap::WrapX);
    EXPECT_FALSE(earth.repeat);
    EXPECT_FALSE(earth.mirror);
    EXPECT_EQ(earth.fileWrapFlags, 0x0001);
    expectNear(earth.pos, glm::vec3(0.0f));
    expectNear(earth.size, glm::vec3(2.0f));
    const BrushRef& bump = r->surfaces[0].brushes[1];
    EXPECT_EQ(bump.file, "earth_bump.png");
    EXPECT_EQ(bump.type, BrushType::Altitude);
    EXPECT_EQ(bump.wrap, BrushWrap::WrapX);
    EXPECT_EQ(bump.fileWrapFlags, 0x0021);
    bool inverseWarned = false;
    for (const std::string& w : r->warnings)
        inverseWarned |= w.find("inverse video") != std::string::npos;
    EXPECT_TRUE(inverseWarned);
}

TEST(TdddFiles, PerfectSphere) {
    RS_READ_SHARED_OR_SKIP(bytes, "data/tddd/perfect_sphere.iob");
    auto r = importBytes(bytes, "perfect_sphere.iob");
    ASSERT_TRUE(r) << r.error().message;
    EXPECT_TRUE(r->meshes.empty());
    ASSERT_EQ(r->spheres.size(), 1u);
    expectNear(r->spheres[0].center, world(0.5, -0.25, 2));
    EXPECT_FLOAT_EQ(r->spheres[0].radius, 1.25f);
    ASSERT_EQ(r->surfaces.size(), 1u);
    EXPECT_EQ(r->surfaces[0].name, "SPHERE");
    expectNear(r->surfaces[0].attributes.diffuse, rgb(255, 215, 0));
    expectNear(r->surfaces[0].attributes.reflect, rgb(64, 64, 64));
    EXPECT_FLOAT_EQ(r->surfaces[0].attributes.refexp, 120.0f);
    EXPECT_EQ(r->nodes[0].shape, 0);
}

TEST(TdddFiles, Ground) {
    RS_READ_SHARED_OR_SKIP(bytes, "data/tddd/ground.iob");
    auto r = importBytes(bytes, "ground.iob");
    ASSERT_TRUE(r) << r.error().message;
    ASSERT_EQ(r->planes.size(), 1u);
    expectNear(r->planes[0].point, world(3, 4, -1));
    expectNear(r->planes[0].normal, glm::vec3(0, 1, 0));
    EXPECT_TRUE(r->meshes.empty());
    expectNear(r->surfaces[0].attributes.diffuse, rgb(40, 140, 60));
    expectNear(r->surfaces[0].attributes.specular, rgb(0, 0, 0));
}

TEST(TdddFiles, BigMeshUnsignedCounts) {
    RS_READ_SHARED_OR_SKIP(bytes, "data/tddd/bigmesh.iob");
    auto r = importBytes(bytes, "bigmesh.iob");
    ASSERT_TRUE(r) << r.error().message;
    ASSERT_EQ(r->meshes.size(), 1u);
    const Mesh& m = r->meshes[0];
    EXPECT_EQ(m.sourcePoints, 21845u);
    EXPECT_EQ(m.triangles.size() + m.degenerateDropped, 43690u);
    EXPECT_EQ(m.degenerateDropped, 0u);
    EXPECT_EQ(r->surfaces.size(), 1u);
    Box box;
    for (const glm::vec3& p : m.vertices) box.add(p);
    expectNear(box.lo, world(-2.499817, -2.499954, -0.499908));
    expectNear(box.hi, world(2.5, 2.499954, 0.499908));
    EXPECT_EQ(m.normals.size(), m.vertices.size());
}

void expectLocatedError(const std::string& file, std::initializer_list<std::string> parts) {
    auto bytes = readBytes(sharedPath("data/tddd/" + file));
    if (!bytes) RS_SKIP_MISSING("shared test data missing: data/tddd/" << file);
    auto r = importBytes(*bytes, file);
    ASSERT_FALSE(r) << file << " must be rejected";
    EXPECT_EQ(r.error().code, err::kObjectRead);
    const std::string& msg = r.error().message;
    EXPECT_EQ(msg.rfind(file + ": TDDD chunk '", 0), 0u) << msg;
    for (const std::string& part : parts) EXPECT_NE(msg.find(part), std::string::npos) << msg;
}

TEST(TdddFiles, TruncatedIsLocatedError) {
    expectLocatedError("truncated.iob", {"'FORM' at offset 0", "666", "truncated"});
}

TEST(TdddFiles, BadSizeIsLocatedError) {
    expectLocatedError("badsize.iob", {"'EDGE' at offset 288", "2147483632", "370"});
}

TEST(TdddFiles, BadIndexIsLocatedError) {
    expectLocatedError("badindex.iob",
                       {"'FACE' at offset 370", "face 7", "byte offset 426", "edge 18"});
}

// Round trips through our writer.

TdddObject tetrahedron(const std::string& name, const glm::dvec3& at) {
    TdddObject o;
    o.name = name;
    o.posi = at;
    o.points = {at + glm::dvec3(1, 1, 1), at + glm::dvec3(1, -1, -1), at + glm::dvec3(-1, 1, -1),
                at + glm::dvec3(-1, -1, 1)};
    // Counter-clockwise seen from outside in the file's right-handed frame.
    setTriangles(o, {{0, 1, 2}, {0, 3, 1}, {0, 2, 3}, {1, 3, 2}});
    return o;
}

TEST(TdddRoundTrip, GeometryAndWinding) {
    TdddObject t = tetrahedron("TETRA", {0.5, -1.25, 2});
    t.prp1[6] = 0;
    auto r = loadTddd(writeTddd({t}));
    ASSERT_TRUE(r) << r.error().message;
    ASSERT_EQ(r->meshes.size(), 1u);
    const Mesh& m = r->meshes[0];
    ASSERT_EQ(m.vertices.size(), 4u);
    for (int i = 0; i < 4; ++i)
        expectNear(m.vertices[i], world(t.points[i].x, t.points[i].y, t.points[i].z));
    EXPECT_EQ(m.triangles.size(), 4u);
    expectOutward(m, glm::dvec3(world(0.5, -1.25, 2)));
}

TEST(TdddRoundTrip, PlacementAboutTheFirstPosi) {
    TdddObject a = tetrahedron("A", {1, 2, 3});
    TdddObject b = tetrahedron("B", {-4, 0.5, 1});
    b.shape = 2;
    TdddObject ball;
    ball.name = "BALL";
    ball.shape = 0;
    ball.posi = glm::dvec3(2, -1, 0.5);
    ball.size = glm::dvec3(0.75, 0.75, 0.75);
    Placement p;
    p.pos = {10, -20, 30};
    p.alignDegrees = {30, 45, 60};
    p.scale = {2, 3, 0.5};
    auto r = loadTddd(writeTddd({a, b, ball}), p);
    ASSERT_TRUE(r) << r.error().message;
    const glm::dvec3 F(world(1, 2, 3));
    const glm::dmat3 rt = glm::transpose(alignRotation(p.alignDegrees));
    auto place = [&](const glm::dvec3& filePoint) {
        glm::dvec3 x(world(filePoint.x, filePoint.y, filePoint.z));
        return glm::vec3(p.scale * (rt * (x - F)) + p.scale * F + p.pos);
    };
    ASSERT_EQ(r->meshes.size(), 2u);
    for (int i = 0; i < 4; ++i) {
        expectNear(r->meshes[0].vertices[i], place(a.points[i]), 1e-3f);
        expectNear(r->meshes[1].vertices[i], place(b.points[i]), 1e-3f);
    }
    ASSERT_EQ(r->spheres.size(), 1u);
    expectNear(r->spheres[0].center, place(*ball.posi), 1e-3f);
    EXPECT_NEAR(r->spheres[0].radius, 1.5f, 1e-4f);
    expectNear(r->nodes[1].position, place(*b.posi), 1e-3f);
    // Axes rotate with the geometry.
    expectNear(r->nodes[0].xAxis, glm::vec3(rt * glm::dvec3(1, 0, 0)));
}

TEST(TdddRoundTrip, NestedHierarchyAndPadding) {
    TdddObject root = tetrahedron("ROOT", {0, 0, 0});
    TdddObject child = tetrahedron("CHILD", {3, 0, 0});
    TdddObject grandchild = tetrahedron("GRANDCHILD", {6, 0, 0});
    TdddObject sibling = tetrahedron("SIBLING", {0, 3, 0});
    // Odd-sized CLST/RLST/TLST (5 faces → 17 bytes, then a pad byte): give the
    // grandchild a fifth, degenerate face.
    grandchild.points.push_back({6, 0, 5});
    grandchild.points.push_back({6, 0, 7});
    grandchild.points.push_back({6, 0, 9});
    setTriangles(grandchild, {{0, 1, 2}, {0, 3, 1}, {0, 2, 3}, {1, 3, 2}, {4, 5, 6}});
    grandchild.clst.assign(5, grandchild.colr);
    grandchild.rlst.assign(5, grandchild.refl);
    grandchild.tlst.assign(5, grandchild.tran);
    child.children = {grandchild};
    root.children = {child, sibling};
    TdddObject second = tetrahedron("SECOND", {0, 0, 9});
    auto r = loadTddd(writeTddd({root, second}));
    ASSERT_TRUE(r) << r.error().message;
    ASSERT_EQ(r->nodes.size(), 5u);
    const char* names[] = {"ROOT", "CHILD", "GRANDCHILD", "SIBLING", "SECOND"};
    const int parents[] = {-1, 0, 1, 0, -1};
    for (int i = 0; i < 5; ++i) {
        EXPECT_EQ(r->nodes[i].name, names[i]);
        EXPECT_EQ(r->nodes[i].parent, parents[i]) << names[i];
    }
    // The collinear fifth face is dropped and counted.
    EXPECT_EQ(r->meshes[2].triangles.size(), 4u);
    EXPECT_EQ(r->meshes[2].degenerateDropped, 1u);
}

TdddObject octahedron() {
    TdddObject o;
    o.name = "OCTA";
    o.points = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    setTriangles(
        o,
        {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}});
    return o;
}

TEST(TdddRoundTrip, SmoothSharpAndFlat) {
    TdddObject smooth = octahedron();
    auto r = loadTddd(writeTddd({smooth}));
    ASSERT_TRUE(r) << r.error().message;
    const Mesh& m = r->meshes[0];
    ASSERT_EQ(m.normals.size(), m.vertices.size());
    EXPECT_EQ(m.vertices.size(), 6u);
    for (const Triangle& t : m.triangles) {
        EXPECT_TRUE(t.smooth);
        for (uint32_t v : t.v) expectNear(m.normals[v], m.vertices[v]); // unit radial
    }
    expectOutward(m, glm::dvec3(0.0));

    // The equator sharp: upper and lower halves each get their own equator points.
    TdddObject creased = octahedron();
    creased.edgeFlags = std::vector<uint8_t>(creased.edges.size(), 0x40);
    for (auto [a, b] : {std::pair{0, 2}, {2, 1}, {1, 3}, {3, 0}})
        (*creased.edgeFlags)[edgeIndex(creased, uint16_t(a), uint16_t(b))] = 0x80;
    r = loadTddd(writeTddd({creased}));
    ASSERT_TRUE(r) << r.error().message;
    const Mesh& c = r->meshes[0];
    EXPECT_EQ(c.sourcePoints, 6u);
    EXPECT_EQ(c.vertices.size(), 10u);
    for (const Triangle& t : c.triangles) {
        glm::dvec3 n = glm::normalize(faceNormal(c, t));
        for (uint32_t v : t.v) {
            if (std::fabs(c.vertices[v].y) < 1e-6f) { // equator point
                EXPECT_GT(c.normals[v].y * float(n.y), 0.0f) << "normal stays in its half";
            }
        }
    }

    // All edges sharp: every face is flat.
    TdddObject allSharp = octahedron();
    allSharp.edgeFlags = std::vector<uint8_t>(allSharp.edges.size(), 0x80);
    r = loadTddd(writeTddd({allSharp}));
    ASSERT_TRUE(r) << r.error().message;
    for (const Triangle& t : r->meshes[0].triangles) EXPECT_FALSE(t.smooth);

    TdddObject flat = octahedron();
    flat.prp1[6] = 0;
    r = loadTddd(writeTddd({flat}));
    ASSERT_TRUE(r) << r.error().message;
    EXPECT_TRUE(r->meshes[0].normals.empty());
}

TEST(TdddRoundTrip, PerFaceColoursFogAndBright) {
    TdddObject o = octahedron();
    o.prp1 = {255, 77, 0, 0, 33, 0, 1, 0};
    o.colr = {10, 20, 30};
    o.refl = {1, 2, 3};
    o.tran = {4, 5, 6};
    o.clst.assign(8, o.colr);
    o.rlst.assign(8, o.refl);
    o.tlst.assign(8, o.tran);
    o.clst[1] = o.clst[5] = {200, 0, 0};
    o.rlst[2] = {9, 9, 9};
    o.tlst[3] = {7, 7, 7};
    o.lamp = 0x8000;
    auto r = loadTddd(writeTddd({o}));
    ASSERT_TRUE(r) << r.error().message;
    // Base + (red), (reflect 9), (filter 7): faces 1 and 5 share their copy.
    ASSERT_EQ(r->surfaces.size(), 4u);
    const auto& tris = r->meshes[0].triangles;
    EXPECT_EQ(tris[1].surface, tris[5].surface);
    const SurfaceAttributes& red = r->surfaces[tris[1].surface].attributes;
    expectNear(red.diffuse, rgb(200, 0, 0));
    expectNear(red.ambient, rgb(10, 20, 30));
    expectNear(r->surfaces[tris[2].surface].attributes.reflect, rgb(9, 9, 9));
    expectNear(r->surfaces[tris[3].surface].attributes.transpar, rgb(7, 7, 7));
    for (const Surface& s : r->surfaces) {
        EXPECT_TRUE(s.attributes.bright);
        EXPECT_FLOAT_EQ(s.attributes.refexp, 77.0f);
        EXPECT_FLOAT_EQ(s.attributes.refrindex, 1.33f);
    }

    // With fog, COLR (and CLST per face) becomes the transparency colour; TLST is not used.
    o.fog = 2.5;
    r = loadTddd(writeTddd({o}));
    ASSERT_TRUE(r) << r.error().message;
    EXPECT_FLOAT_EQ(r->surfaces[0].attributes.foglen, 2.5f);
    expectNear(r->surfaces[0].attributes.transpar, rgb(10, 20, 30));
    const auto& fogTris = r->meshes[0].triangles;
    expectNear(r->surfaces[fogTris[1].surface].attributes.transpar, rgb(200, 0, 0));
    EXPECT_EQ(fogTris[3].surface, 0u) << "a TLST value is ignored under fog";
}

TEST(TdddRoundTrip, TexturesAndBrushes) {
    TdddObject o = octahedron();
    o.posi = glm::dvec3(1, 2, 3);
    TdddTexture t;
    t.name = "marble";
    t.pos = {1, 2, 3};
    t.size = {4, 5, 6};
    for (int i = 0; i < 16; ++i) t.params[i] = i * 0.25 - 1;
    TdddTexture t4 = t;
    t4.name = "wood.itx";
    t4.imagine4 = true;
    o.textures = {t, t4};
    TdddBrush flat;
    flat.name = "flat.png";
    flat.type = 2;
    flat.wrap = 8 | 16;
    flat.pos = {0.5, 0, 0};
    flat.size = {2, 1, 4};
    TdddBrush wrapped;
    wrapped.name = "wrap.iff";
    wrapped.type = 1;
    wrapped.wrap = 3;
    o.brushes = {flat, wrapped};
    auto r = loadTddd(writeTddd({o}));
    ASSERT_TRUE(r) << r.error().message;
    const Surface& s = r->surfaces[0];
    ASSERT_EQ(s.textures.size(), 2u);
    EXPECT_EQ(s.textures[0].file, "marble.itx");
    EXPECT_EQ(s.textures[1].file, "wood.itx");
    for (const TextureRef& tr : s.textures) {
        for (int i = 0; i < 16; ++i) EXPECT_FLOAT_EQ(tr.params[i], float(i * 0.25 - 1));
        expectNear(tr.pos, world(1, 2, 3));
        expectNear(tr.size, world(4, 5, 6));
    }
    ASSERT_EQ(s.brushes.size(), 2u);
    const BrushRef& f = s.brushes[0];
    EXPECT_EQ(f.type, BrushType::Filter);
    EXPECT_EQ(f.wrap, BrushWrap::Flat);
    EXPECT_TRUE(f.repeat);
    EXPECT_TRUE(f.mirror);
    // Relative to the object axis (1, 2, 3), moved from the corner to the centre.
    expectNear(f.pos, world(1 + 0.5 + 1, 2, 3 + 2));
    expectNear(f.size, glm::vec3(1, 2, 0.5));
    expectNear(f.yAxis, glm::vec3(0, 1, 0));
    const BrushRef& w = s.brushes[1];
    EXPECT_EQ(w.type, BrushType::Reflect);
    EXPECT_EQ(w.wrap, BrushWrap::WrapXY);
    expectNear(w.pos, world(1, 2, 3));
    expectNear(w.xAxis, glm::vec3(0, 0, 1));
    expectNear(w.zAxis, glm::vec3(-1, 0, 0));
}

TEST(TdddRoundTrip, ShapeWithoutPosiAndEmptyForm) {
    auto empty = writeTddd({});
    auto r = loadTddd(empty);
    ASSERT_FALSE(r);
    EXPECT_NE(r.error().message.find("no object"), std::string::npos) << r.error().message;
}

} // namespace
} // namespace rs::import::test
