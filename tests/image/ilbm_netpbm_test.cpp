// Our ILBM reader and writer against netpbm's ilbmtoppm and ppmtoilbm, an independent
// implementation: every comparison here must be pixel-exact.
#include "base/files.h"
#include "ilbm_builder.h"
#include "image/compare.h"
#include "image/ilbm.h"
#include "netpbm_oracle.h"
#include "prerequisites.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <gtest/gtest.h>
#include <random>

namespace rs {
namespace {

using test::TempDir;

#define RS_REQUIRE_NETPBM()                                                                        \
    do {                                                                                           \
        if (!test::findTool("ilbmtoppm") || !test::findTool("ppmtoilbm"))                          \
            RS_SKIP_MISSING("netpbm's ilbmtoppm/ppmtoilbm are not on PATH (Debian package "        \
                            "netpbm); the ILBM oracle tests cannot run");                          \
    } while (0)

Expected<Image> decodeFile(const std::string& path, const IlbmReadOptions& options = {}) {
    auto bytes = readFile(path);
    if (!bytes) return bytes.error();
    return decodeIlbm(test::asBytes(*bytes), path, options);
}

// Decodes `file` with us and with ilbmtoppm; colour and mask must agree exactly. Returns a
// one-line summary.
std::string expectSameAsIlbmtoppm(const std::string& file, const TempDir& dir,
                                  const IlbmReadOptions& options = {},
                                  const std::vector<std::string>& ilbmtoppmOptions = {}) {
    SCOPED_TRACE(file);
    auto ours = decodeFile(file, options);
    EXPECT_TRUE(ours.ok()) << (ours ? "" : ours.error().message);
    if (!ours) return "our decoder failed";
    std::string maskPath = dir.file("mask.pbm");
    std::remove(maskPath.c_str());
    std::vector<std::string> args = ilbmtoppmOptions;
    args.insert(args.end(), {"-maskfile", maskPath});
    auto theirs = test::decodeWith("ilbmtoppm", args, file, dir);
    EXPECT_TRUE(theirs.ok()) << (theirs ? "" : theirs.error().message);
    if (!theirs) return "ilbmtoppm failed";

    Image ourRgb = Image::blank(ours->width, ours->height, 3);
    for (size_t i = 0, n = size_t{ours->width} * ours->height; i < n; ++i) {
        std::copy_n(&ours->pixels[i * ours->channels], 3, &ourRgb.pixels[i * 3]);
    }
    auto diff = compareImages(ourRgb, *theirs);
    EXPECT_TRUE(diff.ok()) << (diff ? "" : diff.error().message);
    if (!diff) return "sizes differ";
    EXPECT_TRUE(diff->identical()) << describe(*diff);

    std::string summary = std::to_string(ours->width) + "x" + std::to_string(ours->height);
    if (ours->hasAlpha()) {
        auto mask = test::readPnm(maskPath);
        EXPECT_TRUE(mask.ok()) << "our decoder found alpha but ilbmtoppm wrote no mask";
        if (!mask) return summary + ", mask missing";
        EXPECT_EQ(mask->width, ours->width);
        EXPECT_EQ(mask->height, ours->height);
        size_t wrong = 0;
        for (uint32_t y = 0; y < ours->height && mask->width == ours->width; ++y) {
            for (uint32_t x = 0; x < ours->width; ++x) {
                bool opaque = mask->samples[size_t{y} * mask->width + x] == 1;
                if ((ours->alpha(x, y) == 255) != opaque) ++wrong;
                if (ours->alpha(x, y) != 0 && ours->alpha(x, y) != 255) ++wrong;
            }
        }
        EXPECT_EQ(wrong, 0u) << "pixels whose alpha disagrees with ilbmtoppm's mask";
        summary += " RGBA, mask identical";
    }
    return summary + (diff->identical() ? ", colour identical" : ", colour DIFFERS");
}

std::vector<std::string> iffFilesIn(const std::string& dir) {
    std::vector<std::string> files;
    std::error_code ec;
    for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
        std::string ext = entry.path().extension().string();
        std::transform(ext.begin(), ext.end(), ext.begin(), ::tolower);
        if (entry.is_regular_file() && (ext == ".iff" || ext == ".ilbm" || ext == ".lbm")) {
            files.push_back(entry.path().string());
        }
    }
    std::sort(files.begin(), files.end());
    return files;
}

Image noise(uint32_t width, uint32_t height, unsigned seed) {
    Image image = Image::blank(width, height);
    std::mt19937 random(seed);
    for (uint8_t& v : image.pixels) v = uint8_t(random() & 0xFF);
    return image;
}

// An image using `colours` distinct colours, in blocks and stripes so runs and non-runs mix.
Image fewColours(uint32_t width, uint32_t height, uint32_t colours, unsigned seed) {
    Image image = Image::blank(width, height);
    std::mt19937 random(seed);
    std::vector<std::array<uint8_t, 3>> palette(colours);
    for (uint32_t i = 0; i < colours; ++i) {
        // Distinct by construction; netpbm maps colours exactly.
        palette[i] = {uint8_t(i * 37 % 256), uint8_t(i * 91 % 256 ^ 0x5A), uint8_t(i)};
    }
    for (uint32_t y = 0; y < height; ++y) {
        for (uint32_t x = 0; x < width; ++x) {
            uint32_t c = (x / 5 + y) % 3 == 0 ? random() % colours : (x / 7 + y / 3) % colours;
            std::copy_n(palette[c].data(), 3, image.pixel(x, y));
        }
    }
    // Every colour at least once, so ppmtoilbm needs all the planes we ask for.
    for (uint32_t i = 0; i < colours && i < width * height; ++i) {
        std::copy_n(palette[i].data(), 3, image.pixel(i % width, i / width));
    }
    return image;
}

TEST(IlbmOracle, SharedFilesMatchIlbmtoppm) {
    RS_REQUIRE_NETPBM();
    const std::string dirs[] = {test::sharedDir() + "/data/ilbm",
                                test::sharedDir() + "/scenes/original/brushes"};
    TempDir tmp;
    int compared = 0;
    for (const std::string& dir : dirs) {
        if (!std::filesystem::is_directory(dir)) {
            test::noteMissing(dir + " is absent: its ILBM files are not compared");
            continue;
        }
        for (const std::string& file : iffFilesIn(dir)) {
            auto bytes = readFile(file);
            ASSERT_TRUE(bytes.ok());
            if (!looksLikeIlbm(test::asBytes(*bytes))) {
                // Named .iff but holding something else (earth_bump_small.iff is a PNG): the
                // content decides, and ilbmtoppm has nothing to say about it.
                auto image = readImage(file);
                EXPECT_TRUE(image.ok()) << file << ": " << (image ? "" : image.error().message);
                std::printf("[  NOT IFF ] %s: read by content (%ux%u), no ILBM to compare\n",
                            file.c_str(), image ? image->width : 0, image ? image->height : 0);
                continue;
            }
            std::string summary = expectSameAsIlbmtoppm(file, tmp);
            std::printf("[ COMPARED ] %s: %s\n", file.c_str(), summary.c_str());
            ++compared;
        }
    }
    if (compared == 0) RS_SKIP_MISSING("no shared ILBM files found under " << test::sharedDir());
}

TEST(IlbmOracle, NibbleColormapOptionMatchesAdjustcolors) {
    RS_REQUIRE_NETPBM();
    std::string dir = test::sharedDir() + "/data/ilbm";
    if (!std::filesystem::is_directory(dir)) RS_SKIP_MISSING(dir << " is absent");
    TempDir tmp;
    int compared = 0;
    for (const std::string& file : iffFilesIn(dir)) {
        expectSameAsIlbmtoppm(file, tmp, IlbmReadOptions{.expandNibbleColormap = true},
                              {"-adjustcolors"});
        ++compared;
    }
    EXPECT_GT(compared, 0);
}

struct Generated {
    std::string name;
    Image source;
    std::vector<std::string> ppmtoilbmOptions;
    int planes; // what BMHD must say, so we know ppmtoilbm made the kind of file we wanted
    std::vector<bool> opaque = {}; // for -maskfile
};

TEST(IlbmOracle, FilesMadeByPpmtoilbm) {
    RS_REQUIRE_NETPBM();
    TempDir tmp;
    std::vector<Generated> cases = {
        {"deep packed", noise(37, 5, 1), {"-24force"}, 24},
        {"deep uncompressed", noise(37, 5, 2), {"-24force", "-nocompress"}, 24},
        {"deep long runs", fewColours(200, 9, 3, 3), {"-24force"}, 24},
        {"palette uncompressed", fewColours(45, 7, 7, 4), {"-nocompress"}, 3},
        {"HAM6", noise(53, 6, 5), {"-ham6"}, 6},
        {"HAM6 uncompressed", noise(53, 6, 6), {"-ham6", "-nocompress"}, 6},
        {"HAM8", noise(53, 6, 7), {"-ham8"}, 8},
        {"HAM5", noise(21, 4, 8), {"-hamforce", "-hambits", "3"}, 5},
        {"HAM7", noise(21, 4, 9), {"-hamforce", "-hambits", "5"}, 7},
    };
    for (int planes = 1; planes <= 8; ++planes) {
        uint32_t colours = planes == 1 ? 2 : (1u << planes) - (1u << (planes - 2)) + 1;
        cases.push_back({std::to_string(planes) + " planes",
                         fewColours(67, 9, colours, planes),
                         {"-fixplanes", std::to_string(planes), "-maxplanes", "8"},
                         planes});
    }
    std::vector<bool> mask(40 * 6);
    for (size_t i = 0; i < mask.size(); ++i) mask[i] = (i * 7 / 3 + i / 40) % 3 != 0;
    cases.push_back(
        {"palette mask plane", fewColours(40, 6, 5, 20), {"-mmethod", "maskplane"}, 3, mask});
    cases.push_back(
        {"deep mask plane", noise(40, 6, 21), {"-24force", "-mmethod", "maskplane"}, 24, mask});
    cases.push_back(
        {"HAM6 mask plane", noise(40, 6, 22), {"-ham6", "-mmethod", "maskplane"}, 6, mask});
    cases.push_back({"transparent colour",
                     fewColours(40, 6, 6, 23),
                     {"-mmethod", "transparentcolor"},
                     3,
                     mask});
    cases.push_back({"transparent colour uncompressed",
                     fewColours(40, 6, 9, 24),
                     {"-mmethod", "transparentcolor", "-nocompress"},
                     4,
                     mask});

    for (const Generated& c : cases) {
        SCOPED_TRACE(c.name);
        std::string ppm = tmp.file("source.ppm");
        ASSERT_TRUE(test::writePpm(ppm, c.source).ok());
        std::vector<std::string> argv{"ppmtoilbm"};
        argv.insert(argv.end(), c.ppmtoilbmOptions.begin(), c.ppmtoilbmOptions.end());
        if (!c.opaque.empty()) {
            std::string pbm = tmp.file("mask.in.pbm");
            ASSERT_TRUE(test::writePbm(pbm, c.source.width, c.source.height, c.opaque).ok());
            argv.insert(argv.end(), {"-maskfile", pbm});
        }
        argv.push_back(ppm);
        std::string iff = tmp.file("made.iff");
        test::ToolRun run = test::runTool(argv, iff);
        ASSERT_EQ(run.exitCode, 0) << run.errors;
        auto made = readFile(iff);
        ASSERT_TRUE(made.ok());
        size_t bmhd = made->find("BMHD");
        ASSERT_NE(bmhd, std::string::npos);
        EXPECT_EQ(uint8_t(made->at(bmhd + 16)), c.planes) << "ppmtoilbm made another kind of file";
        std::string summary = expectSameAsIlbmtoppm(iff, tmp);
        auto ours = decodeFile(iff);
        ASSERT_TRUE(ours.ok());
        EXPECT_EQ(ours->hasAlpha(), !c.opaque.empty());
        std::printf("[ COMPARED ] ppmtoilbm %s: %s\n", c.name.c_str(), summary.c_str());
    }
}

TEST(IlbmOracle, ExtraHalfBriteFiles) {
    RS_REQUIRE_NETPBM();
    // ppmtoilbm cannot write EHB, so the file is built here and both readers decode it.
    TempDir tmp;
    for (int compression : {0, 1}) {
        test::IlbmPicture p;
        p.width = 45;
        p.height = 7;
        p.planes = 6;
        p.compression = compression;
        p.camg = 0x80;
        std::string cmap;
        for (int i = 0; i < 32; ++i) {
            cmap += std::string{char(i * 8 + 7), char(255 - i * 5), char(i * 13 % 256)};
        }
        p.cmap = cmap;
        std::mt19937 random(11 + compression);
        for (uint32_t i = 0; i < p.width * p.height; ++i) p.values.push_back(random() % 64);
        std::string file = tmp.file("ehb.iff");
        ASSERT_TRUE(writeFileAtomically(file, test::buildIlbm(p)).ok());
        std::string summary = expectSameAsIlbmtoppm(file, tmp);
        std::printf("[ COMPARED ] EHB, compression %d: %s\n", compression, summary.c_str());
    }
}

TEST(IlbmOracle, DirectColourIsRefusedCleanly) {
    RS_REQUIRE_NETPBM();
    TempDir tmp;
    ASSERT_TRUE(test::writePpm(tmp.file("s.ppm"), noise(9, 3, 30)).ok());
    std::string iff = tmp.file("dc.iff");
    auto run =
        test::runTool({"ppmtoilbm", "-dcforce", "-dcbits", "5", "5", "5", tmp.file("s.ppm")}, iff);
    ASSERT_EQ(run.exitCode, 0) << run.errors;
    auto ours = decodeFile(iff);
    ASSERT_FALSE(ours.ok());
    EXPECT_NE(ours.error().message.find("DCOL"), std::string::npos) << ours.error().message;
}

TEST(IlbmOracle, OurWriterReadsBackExactlyInIlbmtoppm) {
    RS_REQUIRE_NETPBM();
    TempDir tmp;
    struct Case {
        std::string name;
        Image image;
    };
    Image solid = Image::blank(100, 1);
    for (size_t i = 0; i < solid.pixels.size(); ++i) solid.pixels[i] = i % 3 == 1 ? 200 : 17;
    std::vector<Case> cases = {
        {"1x1", noise(1, 1, 40)},
        {"15x3", noise(15, 3, 41)},
        {"16x16", noise(16, 16, 42)},
        {"17x5", noise(17, 5, 43)},
        {"31x1", noise(31, 1, 44)},
        {"33x7", noise(33, 7, 45)},
        {"641x3 noise", noise(641, 3, 46)},
        {"100x1 solid", solid},
        {"200x9 long runs", fewColours(200, 9, 4, 47)},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.name);
        std::string file = tmp.file("ours.iff");
        ASSERT_TRUE(writeImage(file, c.image, ImageFormat::Ilbm).ok());
        auto theirs = test::decodeWith("ilbmtoppm", {}, file, tmp);
        ASSERT_TRUE(theirs.ok()) << theirs.error().message;
        auto diff = compareImages(c.image, *theirs);
        ASSERT_TRUE(diff.ok());
        EXPECT_TRUE(diff->identical()) << describe(*diff);
        auto ours = readImage(file);
        ASSERT_TRUE(ours.ok());
        EXPECT_TRUE(compareImages(c.image, *ours)->identical());
    }
}

} // namespace
} // namespace rs
