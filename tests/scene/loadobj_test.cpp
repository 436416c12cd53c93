// LOADOBJ: objects found on OBJECTPATH, placed, their surfaces, textures and lights, and the
// errors of a missing, malformed or foreign file.
#include "base/error_codes.h"
#include "compiler/compiler.h"
#include "prerequisites.h"
#include "test_support.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <sstream>

namespace rs::scene {
namespace {

namespace fs = std::filesystem;

struct Compiled {
    std::optional<Program> program;
    std::vector<Diagnostic> diagnostics;
    std::string messages;
    int errorCode() const {
        for (const Diagnostic& d : diagnostics)
            if (d.severity == Severity::Error) return d.code;
        return -1;
    }
};

class LoadObj : public ::testing::Test {
  protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() /
               ("rs_loadobj_" + std::to_string(getpid()) + "_" +
                ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::remove_all(dir_);
        fs::create_directories(dir_ / "objects");
        // A tiny NFF scene: two lights, a sphere and a square (two triangles).
        std::ofstream(dir_ / "objects/tiny.nff")
            << "b 0.1 0.2 0.3\n"
               "v\nfrom 0 -5 1\nat 0 0 0\nup 0 0 1\nangle 40\nhither 1\nresolution 64 64\n"
               "l 1 2 3\nl -1 2 3\n"
               "f 1 0 0 0.5 0.5 20 0 1\n"
               "s 0 0 1 0.5\n"
               "f 0 1 0 1 0 1 0 1\n"
               "p 4\n-1 -1 0\n1 -1 0\n1 1 0\n-1 1 0\n";
        std::ofstream(dir_ / "objects/junk.obj") << "this is no object format at all\n";
    }
    void TearDown() override { fs::remove_all(dir_); }

    Compiled compile(const std::string& text) {
        std::string path = (dir_ / "scene.ray").string();
        std::ofstream(path) << text;
        std::ostringstream out;
        DiagnosticEngine diags(&out);
        SourceManager sources;
        Compiled c;
        c.program = compileFile(sources, path, diags, {});
        c.diagnostics = diags.all();
        c.messages = out.str();
        return c;
    }
    fs::path dir_;
};

TEST_F(LoadObj, NffSceneWithItsSurfacesAndLights) {
    Compiled c = compile("OBJECTPATH objects\nLOADOBJ tiny.nff <10,0,0>\nSTARTRENDER\n");
    ASSERT_TRUE(c.program) << c.messages;
    const Scene& s = c.program->scenes[0];
    ASSERT_EQ(s.group.spheres.size(), 1u);
    // NFF (x, y, z) is RayStorm (x, z, y); POS moves it.
    EXPECT_NEAR(s.group.spheres[0].center.x, 10.0f, 1e-5f);
    EXPECT_NEAR(s.group.spheres[0].center.y, 1.0f, 1e-5f);
    EXPECT_NEAR(s.group.spheres[0].center.z, 0.0f, 1e-5f);
    EXPECT_EQ(s.group.triangles.size(), 2u);
    ASSERT_EQ(s.surfaces.size(), 2u);
    EXPECT_NEAR(s.surfaces[s.group.spheres[0].surface].diffuse.r, 0.5f, 1e-5f);
    EXPECT_NE(s.group.triangles[0].surface, s.group.spheres[0].surface);
    ASSERT_EQ(s.lights.size(), 2u);
    EXPECT_TRUE(s.lights[0].shadow);
    EXPECT_NEAR(s.lights[0].color.r, 1.0f / std::sqrt(2.0f), 1e-6f)
        << "lights share the brightness";
    ASSERT_EQ(c.program->dependencies.size(), 1u);
    EXPECT_NE(c.program->dependencies[0].find("tiny.nff"), std::string::npos);
}

TEST_F(LoadObj, SurfaceReplacesEverySurface) {
    Compiled c = compile("OBJECTPATH objects\nNEWSURFACE mine\nDIFFUSE [1,2,3]\nLOADOBJ tiny.nff "
                         "SURFACE=mine\nSTARTRENDER\n");
    ASSERT_TRUE(c.program) << c.messages;
    const Scene& s = c.program->scenes[0];
    EXPECT_EQ(s.surfaces.size(), 1u);
    EXPECT_EQ(s.group.spheres[0].surface, 0u);
    for (const Triangle& t : s.group.triangles) EXPECT_EQ(t.surface, 0u);
}

TEST_F(LoadObj, ScaleAndAlignPlaceTheObject) {
    Compiled c =
        compile("OBJECTPATH objects\nLOADOBJ tiny.nff ALIGN <0,0,90> SCALE <2,2,2>\nSTARTRENDER\n");
    ASSERT_TRUE(c.program) << c.messages;
    glm::vec3 centre = c.program->scenes[0].group.spheres[0].center;
    // world = s ⊙ (Rᵀ·x) + p: the sphere at (0,1,0) turns by the inverse of Rz(90) and doubles.
    EXPECT_NEAR(centre.x, 2.0f, 1e-5f);
    EXPECT_NEAR(centre.y, 0.0f, 1e-5f);
    EXPECT_NEAR(c.program->scenes[0].group.spheres[0].radius, 1.0f, 1e-5f);
}

TEST_F(LoadObj, Errors) {
    EXPECT_EQ(compile("LOADOBJ nowhere.iob\n").errorCode(), err::kObjectOpen);
    EXPECT_EQ(compile("OBJECTPATH objects\nLOADOBJ junk.obj\n").errorCode(), err::kObjectFormat);
    EXPECT_EQ(compile("OBJECTPATH objects\nLOADOBJ tiny.nff SURFACE=nothing\n").errorCode(),
              err::kSurfaceUndefined);
    EXPECT_EQ(compile("OBJECTPATH objects\nLOADOBJ tiny.nff ACTOR=a\n").errorCode(),
              err::kActorUndefined);
    std::ofstream(dir_ / "objects/bad.nff") << "s 0 0 0\n";
    Compiled bad = compile("OBJECTPATH objects\nLOADOBJ bad.nff\n");
    EXPECT_EQ(bad.errorCode(), err::kObjectRead);
    EXPECT_NE(bad.messages.find("bad.nff:2:1: NFF: file ends where the sphere radius"),
              std::string::npos)
        << "the importer's location: " << bad.messages;
}

TEST(LoadObjShared, TdddCubeAndMalformedFiles) {
    std::string shared = test::sharedDir();
    if (shared.empty())
        RS_SKIP_MISSING("the shared reference directory " << RS_SHARED_DIR << " is absent");
    std::string dir = shared + "/data/tddd";
    for (const char* bad : {"truncated.iob", "badsize.iob", "badindex.iob"}) {
        std::string errors;
        auto file = test::compile("OBJECTPATH " + dir + "\nLOADOBJ " + bad + "\n", &errors);
        EXPECT_FALSE(file) << bad;
        EXPECT_NE(errors.find("error[18]"), std::string::npos) << errors;
    }
    std::string errors;
    auto file = test::compile("OBJECTPATH " + dir + "\nLOADOBJ cube.iob\nSTARTRENDER\n", &errors);
    ASSERT_TRUE(file) << errors;
    const fb::Group& g = *file->root().scenes()->Get(0)->groups()->Get(0);
    EXPECT_EQ(g.triangles()->size(), 12u);
}

TEST(LoadObjShared, DegenerateTrianglesOfA3dsFileAreCountedInWarning4) {
    std::string shared = test::sharedDir();
    if (shared.empty())
        RS_SKIP_MISSING("the shared reference directory " << RS_SHARED_DIR << " is absent");
    std::string errors;
    auto file = test::compile("OBJECTPATH " + shared +
                                  "/data/3ds\nLOADOBJ UniversityRacer_chairs.3ds\nSTARTRENDER\n",
                              &errors);
    ASSERT_TRUE(file) << errors;
    EXPECT_NE(errors.find("warning[4]: LOADOBJ: 352 degenerate triangles of "
                          "'UniversityRacer_chairs.3ds' dropped"),
              std::string::npos)
        << errors;
}

} // namespace
} // namespace rs::scene
