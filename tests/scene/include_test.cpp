// INCLUDE and INCLUDEPATH of the plain command form.
#include "base/error_codes.h"
#include "compiler/compiler.h"

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <sstream>

namespace rs {
namespace {

namespace fs = std::filesystem;

class Include : public ::testing::Test {
  protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() /
               ("rs_include_" + std::to_string(getpid()) + "_" +
                ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::remove_all(dir_);
        fs::create_directories(dir_ / "lib" / "deeper");
    }
    void TearDown() override { fs::remove_all(dir_); }
    void write(const std::string& name, const std::string& text) {
        std::ofstream(dir_ / name) << text;
    }

    struct Result {
        std::optional<scene::Program> program;
        std::vector<Diagnostic> diagnostics;
        std::string messages;
    };
    Result compile(const std::string& name) {
        std::ostringstream out;
        DiagnosticEngine diags(&out);
        SourceManager sources;
        Result r;
        r.program = compileFile(sources, (dir_ / name).string(), diags, {});
        r.diagnostics = diags.all();
        r.messages = out.str();
        return r;
    }
    fs::path dir_;
};

TEST_F(Include, NestedFilesRunInPlaceAndAreListed) {
    write("main.ray", "INCLUDE lib/surfaces.ray\nSPHERE red <0,0,0> 1\nINCLUDEPATH "
                      "lib/deeper\nINCLUDE more.ray\nSTARTRENDER\n");
    write("lib/surfaces.ray", "// surfaces\nNEWSURFACE red\nINCLUDE colour.ray\n");
    write("lib/colour.ray", "DIFFUSE [255,0,0]\n");
    write("lib/deeper/more.ray", "SPHERE red <2,0,0> 1\n");
    Result r = compile("main.ray");
    ASSERT_TRUE(r.program) << r.messages;
    const scene::Scene& s = r.program->scenes[0];
    EXPECT_EQ(s.surfaces[0].diffuse, glm::vec3(1, 0, 0)) << "an include beside the including file";
    EXPECT_EQ(s.group.spheres.size(), 2u) << "INCLUDEPATH is searched";
    ASSERT_EQ(r.program->dependencies.size(), 3u);
    EXPECT_NE(r.program->dependencies[0].find("surfaces.ray"), std::string::npos);
}

TEST_F(Include, ErrorsInIncludedFilesNameThatFile) {
    write("main.ray", "INCLUDE part.ray\n");
    write("part.ray", "NEWSURFACE s\nSPHERE s <0,0> 1\n");
    Result r = compile("main.ray");
    ASSERT_FALSE(r.program);
    EXPECT_NE(r.messages.find("part.ray:2:10: error[113]"), std::string::npos) << r.messages;
}

TEST_F(Include, MissingCyclicAndTooDeep) {
    write("missing.ray", "INCLUDE nothere.ray\n");
    Result missing = compile("missing.ray");
    ASSERT_FALSE(missing.program);
    EXPECT_EQ(missing.diagnostics[0].code, err::kFileOpen);
    EXPECT_EQ(missing.diagnostics[0].where.column, 9u);

    write("a.ray", "INCLUDE b.ray\n");
    write("b.ray", "INCLUDE a.ray\n");
    Result cycle = compile("a.ray");
    ASSERT_FALSE(cycle.program);
    EXPECT_EQ(cycle.diagnostics[0].code, err::kIncludeNesting);
    EXPECT_NE(cycle.messages.find("includes itself"), std::string::npos) << cycle.messages;

    // A chain of twelve distinct files goes past the limit of ten.
    for (int i = 0; i < 12; ++i)
        write("d" + std::to_string(i) + ".ray", "INCLUDE d" + std::to_string(i + 1) + ".ray\n");
    write("d12.ray", "NEWSURFACE s\n");
    Result deep = compile("d0.ray");
    ASSERT_FALSE(deep.program);
    EXPECT_EQ(deep.diagnostics[0].code, err::kIncludeNesting);

    write("noarg.ray", "INCLUDE\n");
    EXPECT_EQ(compile("noarg.ray").diagnostics[0].code, err::kSyntax);
}

TEST_F(Include, RexxScriptsCannotSendInclude) {
    write("r.ray", "/* REXX */\n'INCLUDE x.ray'\n");
    Result r = compile("r.ray");
    ASSERT_FALSE(r.program);
    EXPECT_EQ(r.diagnostics[0].code, err::kUnknownCommand);
    EXPECT_NE(r.messages.find("INCLUDE belongs to the plain command form"), std::string::npos);
}

} // namespace
} // namespace rs
