// IMTEXTURE, BRUSH, SETWORLD BACKDROP/REFLMAP in the builder, and the file search rule.
#include "base/error_codes.h"
#include "compiler/compiler.h"
#include "image/image.h"
#include "scene/search.h"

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
};

// Compiles `text` as if it were the file `path` (so relative names resolve against its
// directory).
Compiled compileAt(const std::string& path, const std::string& text) {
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

class TextureCommands : public ::testing::Test {
  protected:
    void SetUp() override {
        root_ = fs::temp_directory_path() /
                ("rs_tex_" + std::to_string(getpid()) + "_" +
                 ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::remove_all(root_);
        fs::create_directories(root_ / "scripts");
        fs::create_directories(root_ / "brushes" / "more");
        Image img = Image::blank(4, 2);
        for (size_t i = 0; i < img.pixels.size(); ++i) img.pixels[i] = static_cast<uint8_t>(i * 10);
        ASSERT_TRUE(writeImage((root_ / "brushes/pic.png").string(), img, ImageFormat::Png));
        ASSERT_TRUE(writeImage((root_ / "brushes/more/other.png").string(), img, ImageFormat::Png));
        std::ofstream(root_ / "brushes/broken.png") << "not a picture";
    }
    void TearDown() override { fs::remove_all(root_); }
    std::string script() const { return (root_ / "scripts/s.ray").string(); }
    fs::path root_;
};

TEST_F(TextureCommands, ImTextureDefaultsAndParameters) {
    Compiled c = compileAt(script(), "NEWSURFACE s\nIMTEXTURE /textures/checker.itx\n"
                                     "IMTEXTURE wood.itx <1,2,3> <0,0,90> <4,5,6> 10 20\n"
                                     "IMTEXTURE MARBLE P10=3 POS <0,1,0>\nSTARTRENDER\n");
    ASSERT_TRUE(c.program) << c.messages;
    const auto& t = c.program->scenes[0].surfaces[0].textures;
    ASSERT_EQ(t.size(), 3u);
    EXPECT_EQ(t[0].kind, texture::Kind::Checker);
    EXPECT_EQ(t[0].axes.size, glm::vec3(32)) << "the module's own default size, not the manual's 1";
    EXPECT_EQ(t[0].axes.pos, glm::vec3(0));
    EXPECT_EQ(t[1].kind, texture::Kind::Wood);
    EXPECT_EQ(t[1].parameters[0], 10.0f);
    EXPECT_EQ(t[1].parameters[1], 20.0f);
    EXPECT_EQ(t[1].parameters[2], 255.0f) << "P3 keeps wood's default blue";
    EXPECT_EQ(t[1].parameters[9], 7.0f) << "octaves default";
    EXPECT_EQ(t[1].axes.pos, glm::vec3(1, 2, 3));
    EXPECT_NEAR(t[1].axes.x.y, 1.0f, 1e-6f) << "ALIGN <0,0,90> turns x towards +y";
    EXPECT_EQ(t[1].axes.size, glm::vec3(4, 5, 6));
    EXPECT_EQ(t[2].kind, texture::Kind::Marble);
    EXPECT_EQ(t[2].parameters[9], 3.0f);
    EXPECT_EQ(t[2].axes.pos, glm::vec3(0, 1, 0));
}

TEST_F(TextureCommands, ImTextureErrors) {
    Compiled c = compileAt(script(), "NEWSURFACE s\nIMTEXTURE imagine:textures/frogskin.itx\n"
                                     "IMTEXTURE checker.itx <0,0,0> <0,0,0> <1,0,1>\n"
                                     "IMTEXTURE checker.itx P12=5\n");
    ASSERT_FALSE(c.program);
    ASSERT_GE(c.diagnostics.size(), 3u);
    EXPECT_EQ(c.diagnostics[0].code, err::kTextureOpen);
    EXPECT_NE(c.diagnostics[0].message.find(
                  "checker, linear, radial, wood, marble, bump, stars, fire, hurricane"),
              std::string::npos)
        << c.diagnostics[0].message;
    EXPECT_EQ(c.diagnostics[1].code, err::kVector) << "a zero axis length";
    EXPECT_EQ(c.diagnostics[2].severity, Severity::Warning) << "checker has 9 parameters";
}

TEST_F(TextureCommands, BrushFoundOnTheAmigaBrushPathAndEmbeddedOnce) {
    Compiled c = compileAt(
        script(), "BRUSHPATH /brushes;/brushes/more\nNEWSURFACE s\n"
                  "BRUSH pic.png COLOR FLAT <0,0,0> <0,0,0> <1,1,1>\n"
                  "BRUSH other.png reflect wrapxy <1,0,0> <0,0,0> <.1,.1,.1> SOFT REPEAT MIRROR\n"
                  "NEWSURFACE t\nBRUSH pic.png FILTER WRAPY <0,0,0> <0,0,0> <1,1,1>\n"
                  "SETWORLD [0,0,0] BACKDROP=pic.png REFLMAP other.png\nSTARTRENDER\n");
    ASSERT_TRUE(c.program) << c.messages;
    const Program& p = *c.program;
    ASSERT_EQ(p.pictures.size(), 2u) << "one picture per file";
    EXPECT_EQ(p.pictures[0].width, 4u);
    EXPECT_EQ(p.pictures[0].pixels[5], 50);
    const auto& s = p.scenes[0].surfaces;
    ASSERT_EQ(s[0].brushes.size(), 2u);
    EXPECT_EQ(s[0].brushes[0].picture, 0u);
    EXPECT_EQ(s[0].brushes[1].picture, 1u);
    EXPECT_EQ(s[0].brushes[1].mapping.type, texture::BrushType::Reflect);
    EXPECT_EQ(s[0].brushes[1].mapping.wrap, texture::BrushWrap::WrapXY);
    EXPECT_TRUE(s[0].brushes[1].mapping.soft && s[0].brushes[1].mapping.repeat &&
                s[0].brushes[1].mapping.mirror);
    EXPECT_EQ(s[1].brushes[0].picture, 0u);
    EXPECT_EQ(p.jobs[0].world.backdrop, 0u);
    EXPECT_EQ(p.jobs[0].world.reflectionMap, 1u);
    ASSERT_EQ(p.dependencies.size(), 2u);
    EXPECT_NE(p.dependencies[0].find("pic.png"), std::string::npos);
}

TEST_F(TextureCommands, BrushErrors) {
    Compiled c = compileAt(
        script(), "BRUSH pic.png COLOR FLAT <0,0,0> <0,0,0> <1,1,1>\nNEWSURFACE s\n"
                  "BRUSH pic.png SHINY FLAT <0,0,0> <0,0,0> <1,1,1>\n"
                  "BRUSH pic.png COLOR TWIST <0,0,0> <0,0,0> <1,1,1>\n"
                  "BRUSH nowhere.png COLOR FLAT <0,0,0> <0,0,0> <1,1,1>\n"
                  "BRUSHPATH /brushes\nBRUSH broken.png COLOR FLAT <0,0,0> <0,0,0> <1,1,1>\n"
                  "BRUSH pic.png COLOR FLAT <0,0,0> <0,0,0>\n"
                  "SETWORLD [0,0,0] BACKDROP gone.png\n");
    ASSERT_FALSE(c.program);
    std::vector<int> codes;
    for (const Diagnostic& d : c.diagnostics)
        if (d.severity == Severity::Error) codes.push_back(d.code);
    EXPECT_EQ(codes, (std::vector<int>{err::kSurfaceUndefined, err::kBrushType, err::kBrushWrap,
                                       err::kBrushOpen, err::kPictureRead, err::kSyntax,
                                       err::kPictureOpen}))
        << c.messages;
    EXPECT_NE(c.messages.find("looked for nowhere.png"), std::string::npos) << c.messages;
}

TEST(Search, AmigaPaths) {
    EXPECT_EQ(amigaToPosix("/brushes"), "../brushes");
    EXPECT_EQ(amigaToPosix("//x/y"), "../../x/y");
    EXPECT_EQ(amigaToPosix("a//b"), "a/../b");
    EXPECT_EQ(amigaToPosix("plain/name.png"), "plain/name.png");
    EXPECT_EQ(amigaToPosix("imagine:textures"), std::nullopt);
    auto c = searchCandidates("/tex/a.png", "scripts", {"/brushes"});
    std::vector<std::string> expected{"/tex/a.png",
                                      "../tex/a.png",
                                      "scripts/../tex/a.png",
                                      "/brushes/../tex/a.png",
                                      "../brushes/../tex/a.png",
                                      "scripts/../brushes/../tex/a.png"};
    EXPECT_EQ(c, expected);
    auto d = searchCandidates("a.png", ".", {"pics", "/up"});
    EXPECT_EQ(d, (std::vector<std::string>{"a.png", "pics/a.png", "/up/a.png", "../up/a.png"}));
}

} // namespace
} // namespace rs::scene
