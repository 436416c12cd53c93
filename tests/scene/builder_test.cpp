#include "base/error_codes.h"
#include "compiler/compiler.h"
#include "import/mesh_builder.h"
#include "math/tolerances.h"
#include "scene/builder.h"

#include <cmath>
#include <glm/geometric.hpp>
#include <gtest/gtest.h>
#include <sstream>

namespace rs::scene {
namespace {

struct Compiled {
    std::optional<Program> program;
    std::string messages;
    std::vector<Diagnostic> diagnostics;
};

Compiled compile(const std::string& text) {
    std::ostringstream out;
    DiagnosticEngine diags(&out);
    SourceManager sources;
    Compiled c;
    c.program = compileText(sources, "t.ray", text, diags);
    c.messages = out.str();
    c.diagnostics = diags.all();
    return c;
}

Program ok(const std::string& text) {
    Compiled c = compile(text);
    EXPECT_TRUE(c.program) << c.messages;
    return c.program ? *c.program : Program{};
}

const std::string kBase = "NEWSURFACE s\nSPHERE s <0,0,0> 1\n";

TEST(Builder, DefaultsOfAFreshScene) {
    Program p = ok(kBase + "STARTRENDER\n");
    ASSERT_EQ(p.jobs.size(), 1u);
    const Job& j = p.jobs[0];
    EXPECT_EQ(j.width, 128u);
    EXPECT_EQ(j.height, 128u);
    EXPECT_EQ(j.camera.position, glm::vec3(0, 0, -10));
    EXPECT_EQ(j.camera.viewpoint, glm::vec3(0));
    EXPECT_EQ(j.camera.viewup, glm::vec3(0, 1, 0));
    EXPECT_EQ(j.camera.fovX, 45.0f);
    EXPECT_EQ(j.camera.fovY, 45.0f);
    EXPECT_EQ(j.camera.focalDistance, 1.0f);
    EXPECT_EQ(j.camera.aperture, 0.0f);
    EXPECT_EQ(j.world.background, glm::vec3(0));
    EXPECT_EQ(j.world.ambient, glm::vec3(0));
    EXPECT_EQ(j.world.fogLength, 0.0f) << "global fog is off by default (code, not doc)";
    EXPECT_EQ(j.world.fogColor, glm::vec3(1));
    EXPECT_FALSE(j.quick);
    EXPECT_EQ(j.left, 0u);
    EXPECT_EQ(j.right, 127u);
    EXPECT_EQ(j.bottom, 127u);
    EXPECT_EQ(j.antialias.samples, 1u);
    EXPECT_FLOAT_EQ(j.antialias.filterWidth, 1.3f);
    EXPECT_EQ(j.antialias.contrast, glm::vec3(51, 38, 76) / 255.0f);
    ASSERT_EQ(p.scenes.size(), 1u);
    EXPECT_EQ(p.scenes[0].octreeDepth, 3u);
    EXPECT_EQ(p.scenes[0].minObjects, 3u);
    const Surface& s = p.scenes[0].surfaces[0];
    EXPECT_EQ(s.ambient, glm::vec3(1));
    EXPECT_EQ(s.diffuse, glm::vec3(1));
    EXPECT_EQ(s.specular, glm::vec3(1));
    EXPECT_EQ(s.difftrans, glm::vec3(0));
    EXPECT_EQ(s.spectrans, glm::vec3(1));
    EXPECT_EQ(s.reflect, glm::vec3(0));
    EXPECT_EQ(s.transpar, glm::vec3(0));
    EXPECT_EQ(s.refexp, 12.0f);
    EXPECT_EQ(s.transexp, 12.0f);
    EXPECT_EQ(s.transluc, 0.0f);
    EXPECT_EQ(s.refrindex, 1.0f);
    EXPECT_EQ(s.foglen, 0.0f);
    EXPECT_FALSE(s.bright);
}

TEST(Builder, GlobalCommandsPositionalAndKeyword) {
    for (const char* form :
         {"SETSCREEN 320 200\nSETCAMERA <1,2,3> <4,5,6> <0,0,1> 30 20 80 2\n"
          "SETWORLD [10,20,30] [1,2,3] RANDJIT FOGLEN=15 FOGHEIGHT=-2 FOGCOLOR=[100,100,100]\n",
          "SETSCREEN RESY 200 RESX=320\nSETCAMERA FY=20 FX 30 VIEWUP <0,0,1> POS <1,2,3> "
          "VIEWPOINT=<4,5,6> APERTURE 2 FOCALDIST 80\n"
          "SETWORLD FOGCOLOR [100,100,100] FOGHEIGHT -2 FOGLEN 15 RANDJIT AMBIENT=[1,2,3] "
          "BACK [10,20,30]\n"}) {
        Program p = ok(std::string(form) + kBase + "STARTRENDER\n");
        ASSERT_EQ(p.jobs.size(), 1u) << form;
        const Job& j = p.jobs[0];
        EXPECT_EQ(j.width, 320u);
        EXPECT_EQ(j.height, 200u);
        EXPECT_EQ(j.camera.position, glm::vec3(1, 2, 3));
        EXPECT_EQ(j.camera.viewpoint, glm::vec3(4, 5, 6));
        EXPECT_EQ(j.camera.viewup, glm::vec3(0, 0, 1));
        EXPECT_EQ(j.camera.fovX, 30.0f);
        EXPECT_EQ(j.camera.fovY, 20.0f);
        EXPECT_EQ(j.camera.focalDistance, 80.0f);
        EXPECT_EQ(j.camera.aperture, 2.0f);
        EXPECT_EQ(j.world.background, glm::vec3(10, 20, 30) / 255.0f);
        EXPECT_EQ(j.world.ambient, glm::vec3(1, 2, 3) / 255.0f);
        EXPECT_TRUE(j.world.randomJitter);
        EXPECT_EQ(j.world.fogLength, 15.0f);
        EXPECT_EQ(j.world.fogHeight, -2.0f);
        EXPECT_EQ(j.world.fogColor, glm::vec3(100 / 255.0f));
        EXPECT_EQ(j.right, 319u);
        EXPECT_EQ(j.bottom, 199u);
    }
}

TEST(Builder, StartRenderArguments) {
    Program p =
        ok("SETSCREEN 100 50\n" + kBase +
           "STARTRENDER QUICK DEPTH 5 FROM 1 TO 2 LEFT 10 TOP 5 RIGHT 200 BOTTOM 20 MINOBJECTS=7 "
           "HYPERSTEP .5\nSTARTRENDER\nSTARTRENDER DEPTH=2\n");
    ASSERT_EQ(p.jobs.size(), 3u);
    const Job& j = p.jobs[0];
    EXPECT_TRUE(j.quick);
    EXPECT_EQ(j.timeFrom, 1.0f);
    EXPECT_EQ(j.timeTo, 2.0f);
    EXPECT_EQ(j.left, 10u);
    EXPECT_EQ(j.top, 5u);
    EXPECT_EQ(j.right, 99u) << "clamped to the picture";
    EXPECT_EQ(j.bottom, 20u);
    EXPECT_EQ(j.hyperstep, 0.5f);
    EXPECT_FALSE(p.jobs[1].quick) << "QUICK is a switch, off unless given";
    EXPECT_EQ(p.jobs[1].right, 99u) << "the box does not persist";
    // DEPTH and MINOBJECTS persist, so job 1 shares job 0's scene; job 2 needs another octree.
    EXPECT_EQ(p.jobs[0].scene, p.jobs[1].scene);
    EXPECT_NE(p.jobs[1].scene, p.jobs[2].scene);
    EXPECT_EQ(p.scenes[p.jobs[1].scene].octreeDepth, 5u);
    EXPECT_EQ(p.scenes[p.jobs[1].scene].minObjects, 7u);
    EXPECT_EQ(p.scenes[p.jobs[2].scene].octreeDepth, 2u);
    EXPECT_EQ(p.scenes[p.jobs[2].scene].minObjects, 7u);
}

TEST(Builder, JobsSnapshotTheSceneAsItStood) {
    Program p =
        ok(kBase + "STARTRENDER\nSAVEPIC a.png\nSETCAMERA <0,0,-20>\nSTARTRENDER\nSAVEPIC b.tga\n"
                   "SPHERE s <3,0,0> 1\nSTARTRENDER\nSAVEPIC c.iff\nSAVEPIC c.png FORMAT=ILBM\n"
                   "CLEANUP\nNEWSURFACE t\nSTARTRENDER\n");
    ASSERT_EQ(p.jobs.size(), 4u);
    EXPECT_EQ(p.jobs[0].scene, p.jobs[1].scene) << "only the camera changed";
    EXPECT_EQ(p.jobs[1].camera.position, glm::vec3(0, 0, -20));
    EXPECT_EQ(p.scenes[p.jobs[1].scene].group.spheres.size(), 1u) << "later objects do not appear";
    EXPECT_EQ(p.scenes[p.jobs[2].scene].group.spheres.size(), 2u);
    EXPECT_EQ(p.scenes[p.jobs[3].scene].group.spheres.size(), 0u) << "CLEANUP starts afresh";
    EXPECT_EQ(p.jobs[3].camera.position, glm::vec3(0, 0, -10)) << "CLEANUP resets the camera";
    ASSERT_EQ(p.jobs[0].outputs.size(), 1u);
    EXPECT_EQ(p.jobs[0].outputs[0].name, "a.png");
    EXPECT_EQ(p.jobs[0].outputs[0].format, ImageFormat::Png);
    EXPECT_EQ(p.jobs[1].outputs[0].format, ImageFormat::Tga);
    ASSERT_EQ(p.jobs[2].outputs.size(), 2u);
    EXPECT_EQ(p.jobs[2].outputs[0].format, ImageFormat::Ilbm);
    EXPECT_EQ(p.jobs[2].outputs[1].format, ImageFormat::Ilbm) << "FORMAT wins over the extension";
    EXPECT_TRUE(p.jobs[3].outputs.empty());
}

TEST(Builder, CleanupResetsEverything) {
    Program p =
        ok("SETSCREEN 20 10\nSETWORLD [1,1,1] RANDJIT FOGLEN 3\nSETCAMERA <1,1,1>\n" + kBase +
           "POINTLIGHT <0,0,0>\nSTARTRENDER DEPTH 6 MINOBJECTS 9\nCLEANUP\nNEWSURFACE "
           "s\nSTARTRENDER\n");
    ASSERT_EQ(p.jobs.size(), 2u);
    const Job& j = p.jobs[1];
    EXPECT_EQ(j.width, 128u);
    EXPECT_FALSE(j.world.randomJitter);
    EXPECT_EQ(j.world.fogLength, 0.0f);
    EXPECT_EQ(j.camera.position, glm::vec3(0, 0, -10));
    const Scene& s = p.scenes[j.scene];
    EXPECT_EQ(s.octreeDepth, 3u);
    EXPECT_EQ(s.minObjects, 3u);
    EXPECT_TRUE(s.lights.empty());
    EXPECT_EQ(s.surfaces.size(), 1u);
}

TEST(Builder, SurfaceAttributes) {
    Program p =
        ok("NEWSURFACE glass BRIGHT\nAMBIENT [1,2,3]\nDIFFUSE [4,5,6]\nSPECULAR [7,8,9]\n"
           "DIFFTRANS [10,11,12]\nSPECTRANS [13,14,15]\nREFLECT [16,17,18]\nTRANSPAR [19,20,21]\n"
           "REFEXP 5\nTRANSEXP 6\nTRANSLUC 0.5\nREFRINDEX 1.33\nFOGLEN 7\nSTARTRENDER\n");
    const Surface& s = p.scenes[0].surfaces[0];
    EXPECT_EQ(s.name, "glass");
    EXPECT_TRUE(s.bright);
    EXPECT_EQ(s.ambient, glm::vec3(1, 2, 3) / 255.0f);
    EXPECT_EQ(s.diffuse, glm::vec3(4, 5, 6) / 255.0f);
    EXPECT_EQ(s.specular, glm::vec3(7, 8, 9) / 255.0f);
    EXPECT_EQ(s.difftrans, glm::vec3(10, 11, 12) / 255.0f);
    EXPECT_EQ(s.spectrans, glm::vec3(13, 14, 15) / 255.0f);
    EXPECT_EQ(s.reflect, glm::vec3(16, 17, 18) / 255.0f);
    EXPECT_EQ(s.transpar, glm::vec3(19, 20, 21) / 255.0f);
    EXPECT_EQ(s.refexp, 5.0f);
    EXPECT_EQ(s.transexp, 6.0f);
    EXPECT_EQ(s.transluc, 0.5f);
    EXPECT_EQ(s.refrindex, 1.33f);
    EXPECT_EQ(s.foglen, 7.0f);
}

TEST(Builder, SurfaceNamesAreCaseSensitiveAndAttributesActOnTheCurrentOne) {
    Program p = ok("NEWSURFACE a\nNEWSURFACE A\nDIFFUSE [255,0,0]\nSPHERE a <0,0,0> 1\nSPHERE A "
                   "<0,0,0> 2\nSTARTRENDER\n");
    const Scene& s = p.scenes[0];
    ASSERT_EQ(s.surfaces.size(), 2u);
    EXPECT_EQ(s.surfaces[0].diffuse, glm::vec3(1));
    EXPECT_EQ(s.surfaces[1].diffuse, glm::vec3(1, 0, 0));
    EXPECT_EQ(s.group.spheres[0].surface, 0u);
    EXPECT_EQ(s.group.spheres[1].surface, 1u);
}

TEST(Builder, Objects) {
    Program p = ok("NEWSURFACE s\nSPHERE s <1,2,3> 4\nSPHERE RADIUS=2 POS=<0,0,0> SURF=s\n"
                   "PLANE s\nPLANE s <0,1,0> <0,0,-2>\n"
                   "TRIANGLE s <0,0,0> <1,0,0> <0,1,0>\n"
                   "TRIANGLE s <0,0,0> <1,0,0> <0,1,0> <0,0,-1> <0,0,-1> <1,1,-1>\nSTARTRENDER\n");
    const Scene& s = p.scenes[0];
    ASSERT_EQ(s.group.spheres.size(), 2u);
    EXPECT_EQ(s.group.spheres[0].center, glm::vec3(1, 2, 3));
    EXPECT_EQ(s.group.spheres[0].radius, 4.0f);
    EXPECT_EQ(s.group.spheres[1].radius, 2.0f);
    ASSERT_EQ(s.planes.size(), 2u);
    EXPECT_EQ(s.planes[0].point, glm::vec3(0));
    EXPECT_EQ(s.planes[0].normal, glm::vec3(0, 1, 0));
    EXPECT_EQ(s.planes[1].normal, glm::vec3(0, 0, -1)) << "normalised";
    ASSERT_EQ(s.group.triangles.size(), 2u);
    EXPECT_FALSE(s.group.triangles[0].smooth);
    EXPECT_TRUE(s.group.triangles[1].smooth);
    EXPECT_NEAR(glm::length(s.group.normals[s.group.triangles[1].v[2]]), 1.0f, 1e-6f);
}

TEST(Builder, Lights) {
    Program p = ok(
        kBase + "POINTLIGHT <1,2,3>\nPOINTLIGHT <0,0,0> [255,0,510] 2 SHADOW FALLOFF 100 NOSTAR\n"
                "SPOTLIGHT <0,10,0> LOOKPOINT <0,0,0>\n"
                "SPOTLIGHT <0,10,0> [255,255,255] <0,0,0> 30 FALLOFFRADIUS 0.5\n"
                "DIRECTIONALLIGHT <0,10,0> <0,-2,0>\nSTARTRENDER\n");
    const auto& l = p.scenes[0].lights;
    ASSERT_EQ(l.size(), 5u);
    EXPECT_EQ(l[0].kind, LightKind::Point);
    EXPECT_EQ(l[0].color, glm::vec3(1));
    EXPECT_FALSE(l[0].shadow);
    EXPECT_EQ(l[0].falloff, 0.0f);
    EXPECT_EQ(l[1].color, glm::vec3(1, 0, 2)) << "colours above 255 are over-bright";
    EXPECT_EQ(l[1].size, 2.0f);
    EXPECT_TRUE(l[1].shadow);
    EXPECT_EQ(l[1].falloff, 100.0f);
    EXPECT_EQ(l[2].kind, LightKind::Spot);
    EXPECT_FLOAT_EQ(l[2].cosAngle, 0.7854f) << "the original's omitted-ANGLE cosine";
    EXPECT_EQ(l[2].falloffRadius, 1.0f);
    EXPECT_FLOAT_EQ(l[3].cosAngle, std::cos(30.0 * M_PI / 180.0)) << "ANGLE is the half-angle";
    EXPECT_EQ(l[3].falloffRadius, 0.5f);
    EXPECT_EQ(l[4].kind, LightKind::Directional);
    EXPECT_EQ(l[4].direction, glm::vec3(0, -2, 0)) << "DIR as given";
}

TEST(Builder, DegenerateTrianglesAreDroppedWithWarning4) {
    Compiled c = compile("NEWSURFACE s\nTRIANGLE s <0,0,0> <1,1,1> <2,2,2>\nTRIANGLE s <0,0,0> "
                         "<0,0,0> <0,1,0>\nSTARTRENDER\n");
    ASSERT_TRUE(c.program) << c.messages;
    EXPECT_TRUE(c.program->scenes[0].group.triangles.empty());
    ASSERT_EQ(c.diagnostics.size(), 2u);
    EXPECT_EQ(c.diagnostics[0].severity, Severity::Warning);
    EXPECT_EQ(c.diagnostics[0].code, err::kTriangle);
    EXPECT_EQ(c.diagnostics[1].where.line, 3u);
}

// One rule for TRIANGLE and for every importer (tolerance::degenerateTriangle): a triangle is
// degenerate when the sine of its angle is below float resolution, whatever its size.
TEST(Builder, OneDegeneracyRuleAtEveryScale) {
    for (double scale : {1e-3, 1.0, 1e4}) {
        auto corner = [&](double x, double y) { return glm::dvec3(x * scale, y * scale, 0.0); };
        // Sines of 1e-6 and 1e-8 between the edges from the first corner.
        EXPECT_FALSE(tolerance::degenerateTriangle(corner(0, 0), corner(1, 0), corner(1, 1e-6)));
        EXPECT_TRUE(tolerance::degenerateTriangle(corner(0, 0), corner(1, 0), corner(1, 1e-8)));
        EXPECT_TRUE(tolerance::degenerateTriangle(corner(0, 0), corner(1, 0), corner(0, 0)));
        EXPECT_EQ(import::isDegenerate(corner(0, 0), corner(1, 0), corner(1, 1e-8)),
                  tolerance::degenerateTriangle(corner(0, 0), corner(1, 0), corner(1, 1e-8)));
    }
    EXPECT_TRUE(tolerance::degenerateTriangle({0, 0, 0}, {1, 0, 0}, {NAN, 0, 0}));
    // TRIANGLE drops the thin one and keeps the other.
    Compiled c = compile("NEWSURFACE s\nTRIANGLE s <0,0,0> <1000,0,0> <1000,0.00001,0>\n"
                         "TRIANGLE s <0,0,0> <1000,0,0> <1000,0.01,0>\nSTARTRENDER\n");
    ASSERT_TRUE(c.program) << c.messages;
    EXPECT_EQ(c.program->scenes[0].group.triangles.size(), 1u);
}

TEST(Builder, GetErrorStrAndQuit) {
    std::ostringstream out;
    DiagnosticEngine diags(&out);
    SceneBuilder b(diags);
    Reply r = b.send({"GETERRORSTR 24", {}, true});
    EXPECT_EQ(r.rc, 0);
    EXPECT_EQ(r.result, "Surface not defined");
    r = b.send({"GETERRORSTR 113", {}, true});
    EXPECT_EQ(r.result, "Invalid vector definition");
    r = b.send({"GETERRORSTR 99", {}, true});
    EXPECT_EQ(r.rc, err::kErrorNumber);
    r = b.send({"QUIT", {}, true});
    EXPECT_EQ(r.rc, 0);
    EXPECT_TRUE(r.stop);
    r = b.send({"SETSCREEN 10 10", {}, true});
    EXPECT_NE(r.rc, 0) << "nothing after QUIT";
}

TEST(Builder, CommandWordsAndKeywordsAreCaseInsensitive) {
    Program p = ok("newsurface s\nsphere s pos=<0,0,0> radius 1\nStartRender quick\n");
    ASSERT_EQ(p.jobs.size(), 1u);
    EXPECT_TRUE(p.jobs[0].quick);
}

TEST(Builder, KnowsEveryCommandOfTheLanguage) {
    std::vector<std::string> names = SceneBuilder::commandNames();
    EXPECT_EQ(names.size(), 48u) << "the 48 commands of RayStorm 2.3";
}

} // namespace
} // namespace rs::scene
