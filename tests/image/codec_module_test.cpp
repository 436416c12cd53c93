// The OpenImageIO codec module: a process that reads and writes only PNG, TGA and ILBM never
// maps OpenImageIO, the first JPEG does (which shows the check can fail), and a module that is
// missing or broken is an error that says what was looked for, where, and for which format.
// This binary does not link OpenImageIO; it sees it only through the module.
#include "ilbm_builder.h"
#include "image/codec_module.h"
#include "image/image.h"
#include "netpbm_oracle.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <sstream>

namespace rs {
namespace {

using test::asBytes;

std::optional<std::string> processMaps() {
    std::ifstream maps("/proc/self/maps");
    if (!maps) return std::nullopt;
    std::stringstream text;
    text << maps.rdbuf();
    return text.str();
}

bool ciRun() {
    const char* ci = std::getenv("CI");
    return ci && std::string(ci) == "true";
}

Image gradient(uint32_t channels) {
    Image image = Image::blank(16, 8, channels);
    for (size_t i = 0; i < image.pixels.size(); ++i) image.pixels[i] = uint8_t(i * 5);
    return image;
}

TEST(CodecModule, OnlyJpegLoadsOpenImageIO) {
    auto before = processMaps();
    if (!before) {
        if (ciRun()) FAIL() << "/proc/self/maps cannot be read";
        GTEST_SKIP() << "/proc/self/maps cannot be read";
    }
    ASSERT_EQ(before->find("libOpenImageIO"), std::string::npos)
        << "OpenImageIO is mapped before any picture: something links it";
    for (ImageFormat format : {ImageFormat::Png, ImageFormat::Tga, ImageFormat::Ilbm}) {
        for (uint32_t channels : {3u, 4u}) {
            SCOPED_TRACE(std::string(formatName(format)) + " " + std::to_string(channels));
            Image image = gradient(channels);
            auto file = encodeImage(image, format);
            ASSERT_TRUE(file.ok()) << file.error().message;
            auto back = decodeImage(asBytes(*file), "picture");
            ASSERT_TRUE(back.ok()) << back.error().message;
            EXPECT_EQ(back->pixels, image.pixels);
        }
    }
    // Garbage that only ILBM, PNG or TGA could claim by its name is refused without probing.
    EXPECT_FALSE(decodeImage(asBytes(std::string(64, 'x')), "junk.png").ok());
    auto during = processMaps();
    ASSERT_TRUE(during);
    EXPECT_EQ(during->find("libOpenImageIO"), std::string::npos)
        << "PNG, TGA or ILBM loaded OpenImageIO";
    EXPECT_EQ(during->find(std::string(codec::kModuleFileName)), std::string::npos);

    auto jpeg = encodeImage(gradient(3), ImageFormat::Jpeg, "gradient.jpg");
    ASSERT_TRUE(jpeg.ok()) << jpeg.error().message;
    auto back = decodeImage(asBytes(*jpeg), "gradient.jpg");
    ASSERT_TRUE(back.ok()) << back.error().message;
    EXPECT_EQ(back->width, 16u);
    auto after = processMaps();
    ASSERT_TRUE(after);
    EXPECT_NE(after->find("libOpenImageIO"), std::string::npos)
        << "a JPEG should have loaded OpenImageIO through the module";
    EXPECT_NE(after->find(std::string(codec::kModuleFileName)), std::string::npos);
}

TEST(CodecModule, CandidatesStartBesideTheExecutable) {
    if (std::getenv(codec::kModuleVariable)) GTEST_SKIP() << "RS_CODEC_MODULE is set";
    std::vector<std::string> candidates = codec::moduleCandidates();
    ASSERT_GE(candidates.size(), 2u);
    std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe");
    std::string name(codec::kModuleFileName);
    EXPECT_EQ(candidates[0], (self.parent_path() / name).string());
    EXPECT_EQ(candidates[1],
              (self.parent_path().parent_path() / "lib" / "raystorm" / name).string());
    // This binary lives in build/tests/image: the build tree's directory is what finds it.
    EXPECT_EQ(candidates.back(),
              (std::filesystem::path(RS_BINARY_DIR) / "lib" / "raystorm" / name).string());
}

// Each case runs in a fresh copy of this binary (the "threadsafe" death-test style re-executes
// it), so the module is not loaded yet when RS_CODEC_MODULE is changed, and the child reports
// the message on stderr for the parent to match.
class CodecModuleDeathTest : public ::testing::Test {
  protected:
    void SetUp() override { GTEST_FLAG_SET(death_test_style, "threadsafe"); }
};

[[noreturn]] void reportAndExit(const Expected<Image>& result) {
    std::fprintf(stderr, "%s\n", result ? "decoded" : result.error().message.c_str());
    std::exit(result ? 1 : 0);
}

[[noreturn]] void reportAndExit(const Expected<std::string>& result) {
    std::fprintf(stderr, "%s\n", result ? "encoded" : result.error().message.c_str());
    std::exit(result ? 1 : 0);
}

TEST_F(CodecModuleDeathTest, MissingModuleNamesThePathAndTheFormat) {
    EXPECT_EXIT(
        {
            setenv(codec::kModuleVariable, "/nonexistent/dir/rs_codec_oiio.so", 1);
            reportAndExit(encodeImage(gradient(3), ImageFormat::Jpeg, "'out.jpg'"));
        },
        ::testing::ExitedWithCode(0),
        "cannot encode 'out.jpg': writing JPEG needs the OpenImageIO codec module "
        "rs_codec_oiio.so: RS_CODEC_MODULE names /nonexistent/dir/rs_codec_oiio.so, which does "
        "not exist");
    EXPECT_EXIT(
        {
            setenv(codec::kModuleVariable, "/nonexistent/dir/rs_codec_oiio.so", 1);
            reportAndExit(decodeImage(asBytes(std::string("\xFF\xD8\xFF\xE0 jpeg", 9)), "in.jpg"));
        },
        ::testing::ExitedWithCode(0),
        "in.jpg: reading JPEG needs the OpenImageIO codec module.*/nonexistent/dir");
    // Without the module, a picture of no format we know says why it could not be probed.
    EXPECT_EXIT(
        {
            setenv(codec::kModuleVariable, "/nonexistent/dir/rs_codec_oiio.so", 1);
            reportAndExit(decodeImage(asBytes(std::string(64, 'x')), "in.bmp"));
        },
        ::testing::ExitedWithCode(0),
        "in.bmp: unknown image format .*OpenImageIO codec module.*/nonexistent/dir");
}

TEST_F(CodecModuleDeathTest, BrokenModuleSaysWhatIsWrongWithIt) {
    test::TempDir tmp;
    std::string text = tmp.file("rs_codec_oiio.so");
    std::ofstream(text) << "not a shared library\n";
    EXPECT_EXIT(
        {
            setenv(codec::kModuleVariable, text.c_str(), 1);
            reportAndExit(encodeImage(gradient(3), ImageFormat::Jpeg, "'out.jpg'"));
        },
        ::testing::ExitedWithCode(0), "JPEG needs .*: cannot load .*rs_codec_oiio.so: ");
    // A real shared library, but not a codec module: libpng's own file, as this process maps it.
    auto maps = processMaps();
    ASSERT_TRUE(maps);
    size_t at = maps->find("/libpng16.so");
    ASSERT_NE(at, std::string::npos) << "libpng is not mapped";
    size_t start = maps->rfind(' ', at) + 1;
    std::string libpng = maps->substr(start, maps->find('\n', at) - start);
    EXPECT_EXIT(
        {
            setenv(codec::kModuleVariable, libpng.c_str(), 1);
            reportAndExit(encodeImage(gradient(3), ImageFormat::Jpeg, "'out.jpg'"));
        },
        ::testing::ExitedWithCode(0), "has no rs_codec_module function");
}

} // namespace
} // namespace rs
