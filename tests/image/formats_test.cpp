// PNG, TGA and JPEG through OpenImageIO, format names, content detection, reproducible and
// atomic output.
#include "base/files.h"
#include "ilbm_builder.h"
#include "image/compare.h"
#include "image/image.h"
#include "netpbm_oracle.h"
#include "prerequisites.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <gtest/gtest.h>
#include <random>
#include <unistd.h>

namespace rs {
namespace {

using test::TempDir;

Image noise(uint32_t width, uint32_t height, uint32_t channels, unsigned seed) {
    Image image = Image::blank(width, height, channels);
    std::mt19937 random(seed);
    for (uint8_t& v : image.pixels) v = uint8_t(random() & 0xFF);
    return image;
}

// Smooth colour fields: what JPEG is meant for.
Image smooth(uint32_t width, uint32_t height) {
    Image image = Image::blank(width, height);
    for (uint32_t y = 0; y < height; ++y) {
        for (uint32_t x = 0; x < width; ++x) {
            uint8_t* p = image.pixel(x, y);
            p[0] = uint8_t(127.5 + 120 * std::sin(x * 0.05));
            p[1] = uint8_t(127.5 + 120 * std::cos(y * 0.07));
            p[2] = uint8_t((x + y) * 255 / (width + height));
        }
    }
    return image;
}

std::string bytesOf(const std::string& path) {
    auto data = readFile(path);
    EXPECT_TRUE(data.ok()) << path;
    return data ? *data : std::string();
}

std::vector<std::string> filesIn(const std::string& dir) {
    std::vector<std::string> names;
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
        names.push_back(entry.path().filename().string());
    }
    return names;
}

void expectIdentical(const Image& a, const Image& b) {
    auto diff = compareImages(a, b);
    ASSERT_TRUE(diff.ok()) << diff.error().message;
    EXPECT_TRUE(diff->identical()) << describe(*diff);
}

TEST(ImageFormats, NamesAndExtensions) {
    EXPECT_EQ(formatFromName("ILBM"), ImageFormat::Ilbm);
    EXPECT_EQ(formatFromName("iff"), ImageFormat::Ilbm);
    EXPECT_EQ(formatFromName("Png"), ImageFormat::Png);
    EXPECT_EQ(formatFromName("TARGA"), ImageFormat::Tga);
    EXPECT_EQ(formatFromName("tga"), ImageFormat::Tga);
    EXPECT_EQ(formatFromName("jpg"), ImageFormat::Jpeg);
    EXPECT_EQ(formatFromName("JPEG"), ImageFormat::Jpeg);
    EXPECT_FALSE(formatFromName("gif"));
    EXPECT_FALSE(formatFromName(""));
    EXPECT_EQ(formatFromExtension("a/b.c/pic.IFF"), ImageFormat::Ilbm);
    EXPECT_EQ(formatFromExtension("pic.ilbm"), ImageFormat::Ilbm);
    EXPECT_EQ(formatFromExtension("pic.lbm"), ImageFormat::Ilbm);
    EXPECT_EQ(formatFromExtension("x.png"), ImageFormat::Png);
    EXPECT_EQ(formatFromExtension("x.Tga"), ImageFormat::Tga);
    EXPECT_EQ(formatFromExtension("x.jpeg"), ImageFormat::Jpeg);
    EXPECT_EQ(formatFromExtension("x.JPG"), ImageFormat::Jpeg);
    EXPECT_FALSE(formatFromExtension("dir.png/file"));
    EXPECT_FALSE(formatFromExtension("noextension"));
    for (ImageFormat f :
         {ImageFormat::Ilbm, ImageFormat::Png, ImageFormat::Tga, ImageFormat::Jpeg}) {
        EXPECT_EQ(formatFromName(formatName(f)), f);
    }
}

TEST(ImageFormats, PngRoundTripIsExactWithStraightAlpha) {
    TempDir tmp;
    for (uint32_t channels : {3u, 4u}) {
        SCOPED_TRACE(channels);
        Image image = noise(29, 11, channels, channels);
        if (channels == 4) {
            image.pixel(0, 0)[3] = 0; // colour under zero alpha must survive
            image.pixel(0, 0)[0] = 200;
            image.pixel(1, 0)[3] = 1;
        }
        std::string path = tmp.file("rt.png");
        ASSERT_TRUE(writeImage(path, image, ImageFormat::Png).ok());
        auto back = readImage(path);
        ASSERT_TRUE(back.ok()) << back.error().message;
        ASSERT_EQ(back->channels, channels);
        expectIdentical(image, *back);
    }
}

TEST(ImageFormats, PngHasTheChunksTheSpecAsksFor) {
    TempDir tmp;
    std::string path = tmp.file("chunks.png");
    ASSERT_TRUE(writeImage(path, noise(7, 5, 3, 9), ImageFormat::Png).ok());
    std::string png = bytesOf(path);
    ASSERT_GT(png.size(), 8u);
    ASSERT_EQ(png.substr(1, 3), "PNG");
    size_t pos = 8;
    int textChunks = 0;
    bool creator = false;
    while (pos + 8 <= png.size()) {
        uint32_t length = uint32_t(uint8_t(png[pos])) << 24 |
                          uint32_t(uint8_t(png[pos + 1])) << 16 |
                          uint32_t(uint8_t(png[pos + 2])) << 8 | uint8_t(png[pos + 3]);
        std::string type = png.substr(pos + 4, 4);
        std::string data = png.substr(pos + 8, length);
        if (type == "IHDR") {
            EXPECT_EQ(uint8_t(data[8]), 8);  // bit depth
            EXPECT_EQ(uint8_t(data[9]), 2);  // colour type RGB
            EXPECT_EQ(uint8_t(data[12]), 0); // no interlace
        }
        if (type == "tEXt" || type == "zTXt" || type == "iTXt") {
            ++textChunks;
            EXPECT_EQ(type, "tEXt");
            creator = creator || data == std::string("Creator\0RayStorm", 16);
        }
        pos += 12 + length;
    }
    EXPECT_EQ(textChunks, 1);
    EXPECT_TRUE(creator) << "no tEXt Creator=RayStorm";
}

TEST(ImageFormats, TgaRoundTripIsExact) {
    TempDir tmp;
    for (uint32_t channels : {3u, 4u}) {
        SCOPED_TRACE(channels);
        Image image = noise(23, 13, channels, 10 + channels);
        if (channels == 4) image.pixel(5, 5)[3] = 0;
        std::string path = tmp.file("rt.tga");
        ASSERT_TRUE(writeImage(path, image, ImageFormat::Tga).ok());
        std::string tga = bytesOf(path);
        ASSERT_GE(tga.size(), 18u);
        EXPECT_EQ(uint8_t(tga[2]), 2) << "uncompressed true colour";
        EXPECT_EQ(uint8_t(tga[16]), channels * 8);
        auto back = readImage(path);
        ASSERT_TRUE(back.ok()) << back.error().message;
        expectIdentical(image, *back);
    }
}

TEST(ImageFormats, OurTgaDecodesTheSameInTgatoppm) {
    if (!test::findTool("tgatoppm")) RS_SKIP_MISSING("netpbm's tgatoppm is not on PATH");
    TempDir tmp;
    Image image = noise(31, 9, 3, 77);
    std::string path = tmp.file("ours.tga");
    ASSERT_TRUE(writeImage(path, image, ImageFormat::Tga).ok());
    auto theirs = test::decodeWith("tgatoppm", {}, path, tmp);
    ASSERT_TRUE(theirs.ok()) << theirs.error().message;
    expectIdentical(image, *theirs);
}

TEST(ImageFormats, OutputIsByteReproducible) {
    TempDir tmp;
    for (ImageFormat format : {ImageFormat::Png, ImageFormat::Tga, ImageFormat::Ilbm}) {
        for (uint32_t channels : {3u, 4u}) {
            SCOPED_TRACE(std::string(formatName(format)) + " " + std::to_string(channels));
            Image image = noise(40, 17, channels, 5);
            std::string a = tmp.file("a.out"), b = tmp.file("b.out");
            ASSERT_TRUE(writeImage(a, image, format).ok());
            usleep(1100 * 1000 / 4); // a different time of day must not show in the bytes
            ASSERT_TRUE(writeImage(b, image, format).ok());
            EXPECT_EQ(bytesOf(a), bytesOf(b));
            auto encoded = encodeImage(image, format);
            ASSERT_TRUE(encoded.ok());
            EXPECT_EQ(*encoded, bytesOf(a));
        }
    }
}

TEST(ImageFormats, JpegQuality75WithinTolerance) {
    TempDir tmp;
    Image image = smooth(96, 64);
    std::string path = tmp.file("q.jpg");
    ASSERT_TRUE(writeImage(path, image, ImageFormat::Jpeg).ok());
    auto back = readImage(path);
    ASSERT_TRUE(back.ok()) << back.error().message;
    auto diff = compareImages(image, *back);
    ASSERT_TRUE(diff.ok());
    // Quality 75 with 4:2:0 chroma on smooth fields: about 40 dB; 32 dB leaves room for other
    // libjpeg builds, and a broken write (wrong channels, flipped rows) falls far below it.
    EXPECT_GT(diff->psnr, 32.0) << describe(*diff);
    EXPECT_LT(diff->maxError, 40) << describe(*diff);

    // Quality 75 scales the JPEG standard's (Annex K) luminance table by 50%: its first
    // entries, 16 11 12 14 12 in zigzag order, become 8 6 6 7 6.
    std::string jpeg = bytesOf(path);
    size_t dqt = jpeg.find("\xFF\xDB");
    ASSERT_NE(dqt, std::string::npos);
    ASSERT_EQ(uint8_t(jpeg[dqt + 4]), 0) << "8-bit table 0 first";
    const int expected[] = {8, 6, 6, 7, 6};
    for (int i = 0; i < 5; ++i) EXPECT_EQ(uint8_t(jpeg[dqt + 5 + i]), expected[i]) << i;
    EXPECT_NE(jpeg.find("\xFF\xC0"), std::string::npos) << "baseline SOF0";

    // Alpha is dropped, not refused.
    Image rgba = noise(8, 8, 4, 3);
    ASSERT_TRUE(writeImage(tmp.file("a.jpg"), rgba, ImageFormat::Jpeg).ok());
    auto rgbaBack = readImage(tmp.file("a.jpg"));
    ASSERT_TRUE(rgbaBack.ok());
    EXPECT_EQ(rgbaBack->channels, 3u);
}

TEST(ImageFormats, SharedTgaFilesMatchTgatoppm) {
    std::string dir = test::sharedDir() + "/data/tga";
    if (!std::filesystem::is_directory(dir)) RS_SKIP_MISSING(dir << " is absent");
    if (!test::findTool("tgatoppm")) RS_SKIP_MISSING("netpbm's tgatoppm is not on PATH");
    TempDir tmp;
    std::vector<std::string> files;
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
        if (entry.path().extension() == ".tga") files.push_back(entry.path().string());
    }
    std::sort(files.begin(), files.end());
    ASSERT_FALSE(files.empty());
    for (const std::string& file : files) {
        SCOPED_TRACE(file);
        auto ours = readImage(file);
        ASSERT_TRUE(ours.ok()) << ours.error().message;
        std::string alphaPath = tmp.file("alpha.pgm");
        std::remove(alphaPath.c_str());
        auto theirs = test::decodeWith("tgatoppm", {"-alphaout=" + alphaPath}, file, tmp);
        ASSERT_TRUE(theirs.ok()) << theirs.error().message;
        Image ourRgb = Image::blank(ours->width, ours->height);
        for (size_t i = 0, n = size_t{ours->width} * ours->height; i < n; ++i) {
            std::copy_n(&ours->pixels[i * ours->channels], 3, &ourRgb.pixels[i * 3]);
        }
        auto diff = compareImages(ourRgb, *theirs);
        ASSERT_TRUE(diff.ok()) << diff.error().message;
        EXPECT_TRUE(diff->identical()) << describe(*diff);
        std::string summary = std::to_string(ours->width) + "x" + std::to_string(ours->height) +
                              (ours->hasAlpha() ? " RGBA" : " RGB") +
                              (diff->identical() ? ", colour identical" : ", colour DIFFERS");
        if (ours->hasAlpha()) {
            auto alpha = test::readPnm(alphaPath);
            ASSERT_TRUE(alpha.ok()) << "tgatoppm wrote no alpha for an RGBA file";
            size_t wrong = 0;
            for (uint32_t y = 0; y < ours->height; ++y) {
                for (uint32_t x = 0; x < ours->width; ++x) {
                    uint32_t a = alpha->samples[size_t{y} * alpha->width + x];
                    if (uint32_t(ours->alpha(x, y)) * alpha->maxval != a * 255) ++wrong;
                }
            }
            EXPECT_EQ(wrong, 0u) << "alpha differs from tgatoppm's";
            summary += wrong == 0 ? ", alpha identical" : ", alpha DIFFERS";
        }
        std::printf("[ COMPARED ] %s: %s\n", file.c_str(), summary.c_str());
    }
}

TEST(ImageFormats, KnownTgaPixels) {
    std::string dir = test::sharedDir() + "/data/tga";
    if (!std::filesystem::is_directory(dir)) RS_SKIP_MISSING(dir << " is absent");
    // dither_rle24_topleft.tga stores rows top first, jumbo_dog_half_uncomp32.tga bottom first;
    // both must come out with row 0 at the top. The values were read from the files' bytes by
    // hand (RLE packets and BGRA order undone), independently of any TGA library.
    auto dither = readImage(dir + "/dither_rle24_topleft.tga");
    ASSERT_TRUE(dither.ok()) << dither.error().message;
    ASSERT_EQ(dither->width, 8u);
    ASSERT_EQ(dither->height, 8u);
    EXPECT_EQ(dither->pixel(0, 0)[0], 0);
    EXPECT_EQ(dither->pixel(1, 0)[0], 129);
    EXPECT_EQ(dither->pixel(0, 7)[0], 255);
    EXPECT_EQ(dither->pixel(7, 7)[1], 85);

    auto dog = readImage(dir + "/jumbo_dog_half_uncomp32.tga");
    ASSERT_TRUE(dog.ok()) << dog.error().message;
    ASSERT_EQ(dog->channels, 4u);
    const uint8_t* p = dog->pixel(88, 5);
    EXPECT_EQ(p[0], 255);
    EXPECT_EQ(p[1], 221);
    EXPECT_EQ(p[2], 153);
    EXPECT_EQ(p[3], 255);
    // The transparent background keeps its colour: straight alpha, not premultiplied to black.
    p = dog->pixel(88, 49);
    EXPECT_EQ(p[0], 119);
    EXPECT_EQ(p[1], 51);
    EXPECT_EQ(p[2], 0);
    EXPECT_EQ(p[3], 0);
}

TEST(ImageFormats, PngFromNetpbmGreyPaletteSixteenBitAndAlpha) {
    if (!test::findTool("pnmtopng")) RS_SKIP_MISSING("netpbm's pnmtopng is not on PATH");
    TempDir tmp;
    // Grey: a PGM becomes a greyscale PNG, which we read as RGB.
    std::string pgm = "P5\n3 1\n255\n";
    pgm += std::string{char(0), char(128), char(255)};
    ASSERT_TRUE(writeFileAtomically(tmp.file("g.pgm"), pgm).ok());
    ASSERT_EQ(test::runTool({"pnmtopng", tmp.file("g.pgm")}, tmp.file("g.png")).exitCode, 0);
    auto grey = readImage(tmp.file("g.png"));
    ASSERT_TRUE(grey.ok()) << grey.error().message;
    ASSERT_EQ(grey->channels, 3u);
    EXPECT_EQ(grey->pixel(1, 0)[0], 128);
    EXPECT_EQ(grey->pixel(1, 0)[2], 128);

    // Palette: with few colours pnmtopng writes colour type 3 by itself.
    Image few = Image::blank(4, 2);
    for (uint32_t x = 0; x < 4; ++x) few.pixel(x, 1)[x % 3] = 250;
    ASSERT_TRUE(test::writePpm(tmp.file("p.ppm"), few).ok());
    ASSERT_EQ(test::runTool({"pnmtopng", tmp.file("p.ppm")}, tmp.file("p.png")).exitCode, 0);
    std::string png = bytesOf(tmp.file("p.png"));
    ASSERT_GT(png.size(), 26u);
    EXPECT_EQ(uint8_t(png[25]), 3) << "expected a palette PNG";
    auto palette = readImage(tmp.file("p.png"));
    ASSERT_TRUE(palette.ok()) << palette.error().message;
    expectIdentical(few, *palette);

    // 16 bits: converted to 8 with rounding (0x8080 -> 0x80, 0xFFFF -> 0xFF).
    std::string ppm16 = "P6\n1 1\n65535\n";
    ppm16 += std::string{char(0x80), char(0x80), char(0xFF), char(0xFF), char(0x00), char(0x00)};
    ASSERT_TRUE(writeFileAtomically(tmp.file("d.ppm"), ppm16).ok());
    ASSERT_EQ(test::runTool({"pnmtopng", tmp.file("d.ppm")}, tmp.file("d.png")).exitCode, 0);
    auto deep = readImage(tmp.file("d.png"));
    ASSERT_TRUE(deep.ok()) << deep.error().message;
    EXPECT_EQ(deep->pixel(0, 0)[0], 0x80);
    EXPECT_EQ(deep->pixel(0, 0)[1], 0xFF);
    EXPECT_EQ(deep->pixel(0, 0)[2], 0x00);

    // Alpha stays straight: colour 200 under alpha 100 reads as 200, not 200*100/255.
    Image colour = Image::blank(2, 1);
    colour.pixel(0, 0)[0] = 200;
    colour.pixel(1, 0)[1] = 180;
    ASSERT_TRUE(test::writePpm(tmp.file("c.ppm"), colour).ok());
    std::string alpha = "P5\n2 1\n255\n";
    alpha += std::string{char(100), char(0)};
    ASSERT_TRUE(writeFileAtomically(tmp.file("a.pgm"), alpha).ok());
    ASSERT_EQ(test::runTool({"pnmtopng", "-alpha=" + tmp.file("a.pgm"), tmp.file("c.ppm")},
                            tmp.file("c.png"))
                  .exitCode,
              0);
    auto straight = readImage(tmp.file("c.png"));
    ASSERT_TRUE(straight.ok()) << straight.error().message;
    ASSERT_EQ(straight->channels, 4u);
    EXPECT_EQ(straight->pixel(0, 0)[0], 200);
    EXPECT_EQ(straight->alpha(0, 0), 100);
    EXPECT_EQ(straight->pixel(1, 0)[1], 180);
    EXPECT_EQ(straight->alpha(1, 0), 0);
}

TEST(ImageFormats, ContentDecidesNotTheName) {
    TempDir tmp;
    Image image = noise(6, 4, 3, 12);
    ASSERT_TRUE(writeImage(tmp.file("really-png.iff"), image, ImageFormat::Png).ok());
    ASSERT_TRUE(writeImage(tmp.file("really-ilbm.png"), image, ImageFormat::Ilbm).ok());
    ASSERT_TRUE(writeImage(tmp.file("tga-without-extension"), image, ImageFormat::Tga).ok());
    for (const char* name : {"really-png.iff", "really-ilbm.png", "tga-without-extension"}) {
        SCOPED_TRACE(name);
        auto back = readImage(tmp.file(name));
        ASSERT_TRUE(back.ok()) << back.error().message;
        expectIdentical(image, *back);
    }
    std::string png = bytesOf(tmp.file("really-png.iff"));
    auto fromMemory = decodeImage(test::asBytes(png), "memory");
    ASSERT_TRUE(fromMemory.ok());
    expectIdentical(image, *fromMemory);
}

TEST(ImageFormats, DecodingMemoryNeverReadsTheNamedFile) {
    TempDir tmp;
    // Real pictures sit under the names; the bytes handed over are not a picture at all.
    std::string junk(300, 'x');
    for (const char* name : {"real-picture", "real-picture.bmp", "real-picture.png"}) {
        SCOPED_TRACE(name);
        std::string path = tmp.file(name);
        ASSERT_TRUE(writeImage(path, noise(5, 5, 3, 1), ImageFormat::Png).ok());
        auto image = decodeImage(test::asBytes(junk), path);
        ASSERT_FALSE(image.ok()) << "decoded the file on disk instead of the bytes";
        EXPECT_EQ(image.error().message.rfind(path + ": ", 0), 0u) << image.error().message;
    }
    auto png = decodeImage(test::asBytes(junk), "x.png");
    ASSERT_FALSE(png.ok());
    EXPECT_NE(png.error().message.find("no PNG signature"), std::string::npos);
}

TEST(ImageFormats, SharedBrushesAllLoad) {
    std::string dir = test::sharedDir() + "/scenes/original/brushes";
    if (!std::filesystem::is_directory(dir)) RS_SKIP_MISSING(dir << " is absent");
    int loaded = 0;
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
        SCOPED_TRACE(entry.path().string());
        auto image = readImage(entry.path().string());
        EXPECT_TRUE(image.ok()) << (image ? "" : image.error().message);
        if (image) {
            EXPECT_TRUE(checkImage(*image).ok());
        }
        ++loaded;
    }
    EXPECT_GT(loaded, 0);
}

TEST(ImageFormats, SharedPngBrushesMatchPngtopam) {
    std::string dir = test::sharedDir() + "/scenes/original/brushes";
    if (!std::filesystem::is_directory(dir)) RS_SKIP_MISSING(dir << " is absent");
    if (!test::findTool("pngtopam")) RS_SKIP_MISSING("netpbm's pngtopam is not on PATH");
    TempDir tmp;
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
        std::string ext = entry.path().extension().string();
        if (ext != ".png" && ext != ".PNG") continue;
        std::string file = entry.path().string();
        SCOPED_TRACE(file);
        auto ours = readImage(file);
        ASSERT_TRUE(ours.ok()) << ours.error().message;
        auto theirs = test::decodeWith("pngtopam", {}, file, tmp);
        ASSERT_TRUE(theirs.ok()) << theirs.error().message;
        Image ourRgb = Image::blank(ours->width, ours->height);
        for (size_t i = 0, n = size_t{ours->width} * ours->height; i < n; ++i) {
            std::copy_n(&ours->pixels[i * ours->channels], 3, &ourRgb.pixels[i * 3]);
        }
        auto diff = compareImages(ourRgb, *theirs);
        ASSERT_TRUE(diff.ok());
        EXPECT_TRUE(diff->identical()) << describe(*diff);
    }
}

TEST(AtomicWrite, UnwritableDirectoryFailsAndLeavesNothing) {
    TempDir tmp;
    std::string dir = tmp.file("locked");
    ASSERT_TRUE(std::filesystem::create_directory(dir));
    std::string target = dir + "/out.png";
    if (geteuid() == 0) {
        // Permissions do not stop root; a directory that is missing does.
        target = tmp.file("missing-dir") + "/out.png";
    } else {
        std::filesystem::permissions(dir, std::filesystem::perms::owner_read |
                                              std::filesystem::perms::owner_exec);
    }
    for (ImageFormat format :
         {ImageFormat::Png, ImageFormat::Ilbm, ImageFormat::Tga, ImageFormat::Jpeg}) {
        auto written = writeImage(target, noise(4, 4, 3, 1), format);
        ASSERT_FALSE(written.ok());
        EXPECT_NE(written.error().message.find(target), std::string::npos)
            << written.error().message;
    }
    std::filesystem::permissions(dir, std::filesystem::perms::owner_all);
    EXPECT_TRUE(filesIn(dir).empty());
    EXPECT_FALSE(std::filesystem::exists(tmp.file("missing-dir")));
}

TEST(AtomicWrite, FailedRenameLeavesNoTemporaryFile) {
    TempDir tmp;
    // The target is a non-empty directory, so the final rename fails after the data is written.
    std::string target = tmp.file("target.png");
    ASSERT_TRUE(std::filesystem::create_directory(target));
    ASSERT_TRUE(writeFileAtomically(target + "/keep", "x").ok());
    auto written = writeImage(target, noise(4, 4, 3, 1), ImageFormat::Png);
    ASSERT_FALSE(written.ok());
    EXPECT_NE(written.error().message.find("target.png"), std::string::npos);
    std::vector<std::string> names = filesIn(tmp.path());
    EXPECT_EQ(names, std::vector<std::string>{"target.png"});
}

TEST(AtomicWrite, BadImageWritesNothing) {
    TempDir tmp;
    Image broken{4, 4, 3, std::vector<uint8_t>(10)};
    auto written = writeImage(tmp.file("x.png"), broken, ImageFormat::Png);
    ASSERT_FALSE(written.ok());
    EXPECT_NE(written.error().message.find("x.png"), std::string::npos);
    EXPECT_TRUE(filesIn(tmp.path()).empty());
}

} // namespace
} // namespace rs
