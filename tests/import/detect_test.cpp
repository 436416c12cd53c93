// Format detection by content, and what importObject says about files it cannot read.
#include "base/error_codes.h"
#include "prerequisites.h"
#include "test_support.h"

namespace rs::import::test {
namespace {

std::optional<Format> detect(const std::string& s) {
    return detectFormat(
        std::span<const uint8_t>(reinterpret_cast<const uint8_t*>(s.data()), s.size()));
}

TEST(Detect, ByMagicAndText) {
    EXPECT_EQ(detect(std::string("FORM\0\0\0\x04TDDD", 12)), Format::Tddd);
    EXPECT_EQ(detect(std::string("MM\x20\0\0\0", 6)), Format::ThreeDS);
    EXPECT_EQ(detect(std::string("MM\x02\0\0\0", 6)), std::nullopt) << "length below 6";
    EXPECT_EQ(detect("b 0.078 0.361 0.753\n"), Format::Nff);
    EXPECT_EQ(detect("\n#red\nf 1.0 0.0 0.0"), Format::Nff);
    EXPECT_EQ(detect("# viewpoint\nv\nfrom 0 3 10"), Format::Nff);
    EXPECT_EQ(detect("nff\nversion 3.0\n"), Format::Nff) << "so importObject can explain";
    EXPECT_EQ(detect("# only a comment"), std::nullopt);
    EXPECT_EQ(detect("hello world"), std::nullopt);
    EXPECT_EQ(detect(std::string("s\0 1 2", 6)), std::nullopt) << "binary is not NFF";
    EXPECT_EQ(detect(""), std::nullopt);
}

TEST(Detect, SharedFilesByContentNotName) {
    const std::pair<const char*, Format> files[] = {
        {"data/tddd/cube.iob", Format::Tddd},      {"data/3ds/jeep1.3ds", Format::ThreeDS},
        {"data/3ds/Granate.3DS", Format::ThreeDS}, {"data/nff/spd_small/balls_s2.nff", Format::Nff},
        {"data/nff/cone.nff", Format::Nff},        {"data/nff/spheres.nff", Format::Nff},
    };
    for (const auto& [file, format] : files) {
        auto bytes = readBytes(sharedPath(file));
        if (!bytes) RS_SKIP_MISSING("shared test data missing: " << sharedPath(file));
        // Binary formats by their first 16 bytes, like the original's type table; NFF text
        // may open with comments, so it gets the whole file (as importObject gives it).
        size_t n = format == Format::Nff ? bytes->size() : std::min<size_t>(bytes->size(), 16);
        EXPECT_EQ(detectFormat(std::span<const uint8_t>(bytes->data(), n)), format) << file;
    }
}

TEST(Detect, UnsupportedAndUnknown) {
    auto bytes = readBytes(sharedPath("data/lwo/ConcavePolygon.lwo"));
    if (!bytes) RS_SKIP_MISSING("shared test data missing: data/lwo/ConcavePolygon.lwo");
    auto r = importBytes(*bytes, "ConcavePolygon.lwo");
    ASSERT_FALSE(r);
    EXPECT_EQ(r.error().code, err::kObjectFormat);
    EXPECT_NE(r.error().message.find("LWOB"), std::string::npos) << r.error().message;

    std::vector<uint8_t> junk{1, 2, 3, 4};
    r = importBytes(junk, "junk.bin");
    ASSERT_FALSE(r);
    EXPECT_EQ(r.error().code, err::kObjectFormat);
    EXPECT_EQ(r.error().message, "junk.bin: unknown object format");

    r = importBytes({}, "empty.iob");
    ASSERT_FALSE(r);
    EXPECT_EQ(r.error().code, err::kObjectRead);
}

TEST(Detect, ImportObjectFileReportsMissingFile) {
    auto r = importObjectFile("/nonexistent/object.iob", {});
    ASSERT_FALSE(r);
    EXPECT_EQ(r.error().code, err::kObjectOpen);
}

} // namespace
} // namespace rs::import::test
