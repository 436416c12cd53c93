// Our ILBM encoder and decoder on their own: the layout RayStorm writes, round trips, and
// hand-built files for each pixel kind.
#include "ilbm_builder.h"
#include "image/compare.h"
#include "image/ilbm.h"

#include <gtest/gtest.h>
#include <random>

namespace rs {
namespace {

using test::asBytes;
using test::buildIlbm;
using test::IlbmPicture;

Image noise(uint32_t width, uint32_t height, uint32_t channels, unsigned seed) {
    Image image = Image::blank(width, height, channels);
    std::mt19937 random(seed);
    for (uint8_t& v : image.pixels) v = uint8_t(random() & 0xFF);
    return image;
}

Image gradient(uint32_t width, uint32_t height) {
    Image image = Image::blank(width, height);
    for (uint32_t y = 0; y < height; ++y) {
        for (uint32_t x = 0; x < width; ++x) {
            uint8_t* p = image.pixel(x, y);
            p[0] = uint8_t(x * 255 / std::max(1u, width - 1));
            p[1] = uint8_t(y * 255 / std::max(1u, height - 1));
            p[2] = uint8_t((x / 8 + y / 8) % 2 ? 200 : 30);
        }
    }
    return image;
}

uint32_t readBe32(const std::string& s, size_t at) {
    return uint32_t(uint8_t(s[at])) << 24 | uint32_t(uint8_t(s[at + 1])) << 16 |
           uint32_t(uint8_t(s[at + 2])) << 8 | uint8_t(s[at + 3]);
}
uint32_t readBe16(const std::string& s, size_t at) {
    return uint32_t(uint8_t(s[at])) << 8 | uint8_t(s[at + 1]);
}

// Unpacks one plane-row and insists its codes end exactly at the row's end.
std::string unpackPlaneRow(const std::string& body, size_t& pos, size_t rowBytes) {
    std::string row;
    while (row.size() < rowBytes) {
        auto control = int8_t(body.at(pos++));
        if (control >= 0) {
            row += body.substr(pos, size_t(control) + 1);
            pos += size_t(control) + 1;
        } else if (control != -128) {
            row.append(size_t(1 - control), body.at(pos++));
        }
    }
    EXPECT_EQ(row.size(), rowBytes) << "a ByteRun1 code crosses a plane-row boundary";
    return row;
}

Image decodeOrFail(const std::string& file) {
    auto image = decodeIlbm(asBytes(file), "test.iff");
    EXPECT_TRUE(image.ok()) << (image ? "" : image.error().message);
    return image ? *image : Image{};
}

std::string decodeError(const std::string& file) {
    auto image = decodeIlbm(asBytes(file), "bad.iff");
    EXPECT_FALSE(image.ok());
    return image ? "" : image.error().message;
}

std::string rgb(std::initializer_list<int> values) {
    std::string s;
    for (int v : values) s.push_back(char(v));
    return s;
}

TEST(IlbmEncoder, WritesTheLayoutRayStormWrites) {
    Image image = noise(17, 3, 3, 1);
    image.pixel(0, 0)[0] = 0x81; // red bits 0 and 7 of the leftmost pixel
    image.pixel(0, 0)[1] = 0x02;
    image.pixel(0, 0)[2] = 0x00;
    auto encoded = encodeIlbm(image);
    ASSERT_TRUE(encoded.ok());
    const std::string& f = *encoded;
    ASSERT_EQ(f.substr(0, 4), "FORM");
    EXPECT_EQ(readBe32(f, 4), f.size() - 8);
    EXPECT_EQ(f.substr(8, 4), "ILBM");
    ASSERT_EQ(f.substr(12, 4), "BMHD");
    ASSERT_EQ(readBe32(f, 16), 20u);
    EXPECT_EQ(readBe16(f, 20), 17u);    // width
    EXPECT_EQ(readBe16(f, 22), 3u);     // height
    EXPECT_EQ(readBe32(f, 24), 0u);     // x, y
    EXPECT_EQ(uint8_t(f[28]), 24);      // planes
    EXPECT_EQ(uint8_t(f[29]), 0);       // masking
    EXPECT_EQ(uint8_t(f[30]), 1);       // ByteRun1
    EXPECT_EQ(uint8_t(f[31]), 0);       // pad
    EXPECT_EQ(readBe16(f, 32), 0u);     // transparent colour
    EXPECT_EQ(uint8_t(f[34]), 1);       // x aspect
    EXPECT_EQ(uint8_t(f[35]), 1);       // y aspect
    EXPECT_EQ(readBe16(f, 36), 17u);    // page width
    EXPECT_EQ(readBe16(f, 38), 3u);     // page height
    ASSERT_EQ(f.substr(40, 4), "BODY"); // nothing between BMHD and BODY
    uint32_t bodySize = readBe32(f, 44);
    EXPECT_EQ(f.size(), 48 + bodySize + (bodySize & 1)); // nothing after BODY

    std::string body = f.substr(48, bodySize);
    size_t pos = 0;
    const size_t rowBytes = 4; // 2 * ceil(17 / 16)
    for (uint32_t y = 0; y < image.height; ++y) {
        for (int plane = 0; plane < 24; ++plane) {
            std::string row = unpackPlaneRow(body, pos, rowBytes);
            for (uint32_t x = 0; x < image.width; ++x) {
                int expected = image.pixel(x, y)[plane / 8] >> (plane % 8) & 1;
                int bit = uint8_t(row[x / 8]) >> (7 - x % 8) & 1;
                ASSERT_EQ(bit, expected) << "plane " << plane << " x " << x << " y " << y;
            }
            for (uint32_t x = image.width; x < rowBytes * 8; ++x) {
                EXPECT_EQ(uint8_t(row[x / 8]) >> (7 - x % 8) & 1, 0) << "padding bits are zero";
            }
        }
    }
    EXPECT_EQ(pos, body.size());
}

TEST(IlbmEncoder, RoundTripsThroughOurDecoder) {
    struct Case {
        uint32_t width, height, channels;
        bool smooth;
    };
    for (Case c : {Case{1, 1, 3, false}, Case{15, 2, 3, false}, Case{16, 3, 3, false},
                   Case{17, 5, 3, true}, Case{33, 7, 3, false}, Case{320, 4, 3, true},
                   Case{641, 3, 3, false}, Case{3, 2, 4, false}, Case{31, 9, 4, false}}) {
        SCOPED_TRACE(std::to_string(c.width) + "x" + std::to_string(c.height) + "x" +
                     std::to_string(c.channels));
        Image image = c.smooth ? gradient(c.width, c.height)
                               : noise(c.width, c.height, c.channels, c.width * 31 + c.height);
        auto encoded = encodeIlbm(image);
        ASSERT_TRUE(encoded.ok());
        Image back = decodeOrFail(*encoded);
        ASSERT_EQ(back.channels, image.channels);
        auto diff = compareImages(image, back);
        ASSERT_TRUE(diff.ok());
        EXPECT_TRUE(diff->identical()) << describe(*diff);
    }
}

TEST(IlbmEncoder, PacksLongRunsAndSurvivesNoRuns) {
    Image solid = Image::blank(640, 2);
    for (size_t i = 0; i < solid.pixels.size(); i += 3) solid.pixels[i] = 0xFF;
    auto packed = encodeIlbm(solid);
    ASSERT_TRUE(packed.ok());
    // 48 plane-rows of 80 equal bytes: one run code each (2 bytes) where 128 > 80.
    EXPECT_LT(packed->size(), 48 + 48 * 2 + 8u);
    EXPECT_TRUE(compareImages(solid, decodeOrFail(*packed))->identical());

    Image alternating = Image::blank(300, 1);
    for (uint32_t x = 0; x < 300; ++x) alternating.pixel(x, 0)[0] = x % 2 ? 0x55 : 0xAA;
    auto literal = encodeIlbm(alternating);
    ASSERT_TRUE(literal.ok());
    EXPECT_TRUE(compareImages(alternating, decodeOrFail(*literal))->identical());
}

TEST(IlbmEncoder, RefusesWhatBmhdCannotHold) {
    EXPECT_FALSE(encodeIlbm(Image::blank(0, 0)).ok());
    Image wide{70000, 1, 3, std::vector<uint8_t>(70000 * 3)};
    auto tooWide = encodeIlbm(wide);
    ASSERT_FALSE(tooWide.ok());
    EXPECT_NE(tooWide.error().message.find("65535"), std::string::npos);
    EXPECT_FALSE(encodeIlbm(Image{2, 2, 2, std::vector<uint8_t>(8)}).ok());
    EXPECT_FALSE(encodeIlbm(Image{2, 2, 3, std::vector<uint8_t>(5)}).ok());
}

TEST(IlbmDecoder, PaletteWithShortCmap) {
    IlbmPicture p;
    p.width = 5;
    p.planes = 3; // 8 addressable colours, 3 given
    p.cmap = rgb({10, 20, 30, 40, 50, 60, 70, 80, 90});
    p.values = {0, 1, 2, 1, 0};
    Image image = decodeOrFail(buildIlbm(p));
    ASSERT_EQ(image.channels, 3u);
    EXPECT_EQ(image.pixel(2, 0)[0], 70);
    EXPECT_EQ(image.pixel(3, 0)[2], 60);

    p.values[4] = 5;
    std::string message = decodeError(buildIlbm(p));
    EXPECT_NE(message.find("bad.iff"), std::string::npos);
    EXPECT_NE(message.find("colour 5"), std::string::npos) << message;
    EXPECT_NE(message.find("only 3 entries"), std::string::npos) << message;
}

TEST(IlbmDecoder, NoCmapMeansGreyLevels) {
    IlbmPicture p;
    p.width = 8;
    p.planes = 3;
    p.values = {0, 1, 2, 3, 4, 5, 6, 7};
    Image image = decodeOrFail(buildIlbm(p));
    const int grey[] = {0, 36, 73, 109, 146, 182, 219, 255};
    for (uint32_t x = 0; x < 8; ++x) {
        EXPECT_EQ(image.pixel(x, 0)[0], grey[x]);
        EXPECT_EQ(image.pixel(x, 0)[2], grey[x]);
    }
}

TEST(IlbmDecoder, ExtraHalfBrite) {
    IlbmPicture p;
    p.width = 4;
    p.planes = 6;
    p.camg = 0x80;
    std::string cmap;
    for (int i = 0; i < 32; ++i) cmap += rgb({i * 8 + 1, 255 - i * 8, 100});
    p.cmap = cmap;
    p.values = {0, 31, 32, 63};
    Image image = decodeOrFail(buildIlbm(p));
    EXPECT_EQ(image.pixel(1, 0)[0], 249);
    EXPECT_EQ(image.pixel(2, 0)[0], 0); // colour 0 (1, 255, 100) halved
    EXPECT_EQ(image.pixel(2, 0)[1], 127);
    EXPECT_EQ(image.pixel(2, 0)[2], 50);
    EXPECT_EQ(image.pixel(3, 0)[0], 124); // colour 31 (249, 7, 100) halved
    EXPECT_EQ(image.pixel(3, 0)[1], 3);

    // A CMAP that spells out all 64 colours is taken as it is.
    for (int i = 32; i < 64; ++i) cmap += rgb({i, i, i});
    p.cmap = cmap;
    image = decodeOrFail(buildIlbm(p));
    EXPECT_EQ(image.pixel(2, 0)[0], 32);
    EXPECT_EQ(image.pixel(3, 0)[2], 63);

    // Without CAMG the same planes are a plain 64-colour palette.
    p.camg.reset();
    image = decodeOrFail(buildIlbm(p));
    EXPECT_EQ(image.pixel(3, 0)[2], 63);
}

TEST(IlbmDecoder, HoldAndModify) {
    IlbmPicture p;
    p.planes = 6;
    p.camg = 0x800;
    p.cmap = rgb({0xA5, 0x5A, 0xC3, 0x13, 0x57, 0x9B});
    // Each row starts from colour register 0 (here not black).
    p.width = 5;
    p.values = {0x20 | 1, 1, 0x30 | 0, 0x10 | 9, 0};
    Image image = decodeOrFail(buildIlbm(p));
    const uint8_t* px = image.pixel(0, 0);
    EXPECT_EQ(px[0], 0x15); // red 1 in the top nibble, 0xA5's low nibble kept
    EXPECT_EQ(px[1], 0x5A);
    EXPECT_EQ(px[2], 0xC3);
    px = image.pixel(2, 0);
    EXPECT_EQ(px[0], 0x13);
    EXPECT_EQ(px[1], 0x07);
    px = image.pixel(3, 0);
    EXPECT_EQ(px[2], 0x9B);
    EXPECT_EQ(image.pixel(4, 0)[0], 0xA5);

    // HAM8: six data bits replace the top six, the low two stay.
    p.planes = 8;
    std::string cmap = rgb({0xA5, 0x5A, 0xC3, 0x13, 0x57, 0x9B});
    cmap.resize(64 * 3, '\0');
    p.cmap = cmap;
    p.values = {1, 0x80 | 63, 0xC0 | 0, 0x40 | 33, 0x80 | 32};
    image = decodeOrFail(buildIlbm(p));
    EXPECT_EQ(image.pixel(1, 0)[0], 255);
    EXPECT_EQ(image.pixel(2, 0)[1], 3);
    EXPECT_EQ(image.pixel(3, 0)[2], 135);
    EXPECT_EQ(image.pixel(4, 0)[0], 131);
}

TEST(IlbmDecoder, MaskPlaneAndTransparentColour) {
    IlbmPicture p;
    p.width = 4;
    p.height = 2;
    p.planes = 2;
    p.cmap = rgb({1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12});
    p.values = {0, 1, 2, 3, 3, 2, 1, 0};
    p.masking = 1;
    p.opaque = {true, false, true, false, false, false, true, true};
    Image image = decodeOrFail(buildIlbm(p));
    ASSERT_EQ(image.channels, 4u);
    for (uint32_t i = 0; i < 8; ++i) {
        EXPECT_EQ(image.alpha(i % 4, i / 4), p.opaque[i] ? 255 : 0) << i;
    }
    EXPECT_EQ(image.pixel(1, 0)[0], 4); // straight alpha: the colour stays

    p.masking = 2;
    p.transparentColour = 2;
    image = decodeOrFail(buildIlbm(p));
    ASSERT_EQ(image.channels, 4u);
    for (uint32_t i = 0; i < 8; ++i) {
        EXPECT_EQ(image.alpha(i % 4, i / 4), p.values[i] == 2 ? 0 : 255) << i;
    }
    EXPECT_EQ(image.pixel(2, 0)[0], 7);

    // The transparent colour may lie past the CMAP: such pixels are transparent black.
    p.transparentColour = 4;
    p.planes = 3;
    p.values[5] = 4;
    image = decodeOrFail(buildIlbm(p));
    EXPECT_EQ(image.alpha(1, 1), 0);
    EXPECT_EQ(image.pixel(1, 1)[0], 0);

    p.masking = 3; // lasso: no alpha
    p.values[5] = 2;
    image = decodeOrFail(buildIlbm(p));
    EXPECT_EQ(image.channels, 3u);
}

TEST(IlbmDecoder, DeepWithAlphaPlanes) {
    IlbmPicture p;
    p.width = 3;
    p.planes = 32;
    p.values = {0x11223344, 0xFF000000, 0x00FFFFFF};
    Image image = decodeOrFail(buildIlbm(p));
    ASSERT_EQ(image.channels, 4u);
    const uint8_t* px = image.pixel(0, 0);
    EXPECT_EQ(px[0], 0x44);
    EXPECT_EQ(px[1], 0x33);
    EXPECT_EQ(px[2], 0x22);
    EXPECT_EQ(px[3], 0x11);
    EXPECT_EQ(image.alpha(2, 0), 0);
}

TEST(IlbmDecoder, SkipsUnknownAndOddChunks) {
    IlbmPicture p;
    p.width = 2;
    p.planes = 24;
    p.values = {0x010203, 0x040506};
    p.camg = 0x800; // meaningless for a deep ILBM
    p.chunksBeforeBody = {{"ANNO", "odd"}, {"DPI ", std::string(4, '\0')}, {"XYZ1", ""}};
    Image image = decodeOrFail(buildIlbm(p));
    EXPECT_EQ(image.pixel(1, 0)[0], 6);
    EXPECT_EQ(image.pixel(1, 0)[2], 4);

    // An odd chunk last in the FORM, with its pad byte left out of the FORM size.
    std::string file = buildIlbm(p) + test::iffChunk("ANNO", "x");
    file.pop_back();
    std::string patched =
        file.substr(0, 4) + test::be32(uint32_t(file.size() - 8)) + file.substr(8);
    EXPECT_EQ(decodeOrFail(patched).width, 2u);
}

TEST(IlbmDecoder, ByteRun1Details) {
    IlbmPicture p;
    p.width = 16;
    p.height = 2;
    p.planes = 1;
    p.compression = 1;
    p.cmap = rgb({0, 0, 0, 255, 255, 255});
    p.values.assign(32, 0);
    std::string file = buildIlbm(p);
    // Replace the BODY: a no-op code, then one run covering both rows (4 bytes) of 0xF0.
    std::string body = rgb({0x80, 0xFD, 0xF0});
    size_t at = file.find("BODY");
    file = file.substr(0, at) + test::iffChunk("BODY", body);
    file = file.substr(0, 4) + test::be32(uint32_t(file.size() - 8)) + file.substr(8);
    Image image = decodeOrFail(file);
    for (uint32_t y = 0; y < 2; ++y) {
        for (uint32_t x = 0; x < 16; ++x) {
            EXPECT_EQ(image.pixel(x, y)[0], (x % 8) < 4 ? 255 : 0) << x << "," << y;
        }
    }
}

TEST(IlbmDecoder, NibbleColormapOption) {
    IlbmPicture p;
    p.width = 2;
    p.planes = 1;
    p.cmap = rgb({0xF0, 0x10, 0x00, 0xA0, 0xB0, 0xC0});
    p.values = {0, 1};
    std::string file = buildIlbm(p);
    Image plain = decodeOrFail(file);
    EXPECT_EQ(plain.pixel(0, 0)[0], 0xF0);
    auto expanded = decodeIlbm(asBytes(file), "x", IlbmReadOptions{.expandNibbleColormap = true});
    ASSERT_TRUE(expanded.ok());
    EXPECT_EQ(expanded->pixel(0, 0)[0], 0xFF);
    EXPECT_EQ(expanded->pixel(0, 0)[1], 0x11);
    EXPECT_EQ(expanded->pixel(1, 0)[2], 0xCC);

    // A CMAP with any low nibble set is a real 8-bit table and is left alone.
    p.cmap = rgb({0xF0, 0x10, 0x01, 0xA0, 0xB0, 0xC0});
    auto real =
        decodeIlbm(asBytes(buildIlbm(p)), "x", IlbmReadOptions{.expandNibbleColormap = true});
    ASSERT_TRUE(real.ok());
    EXPECT_EQ(real->pixel(0, 0)[0], 0xF0);
}

TEST(IlbmDecoder, UnsupportedVariantsAreNamed) {
    IlbmPicture p;
    p.width = 2;
    p.planes = 12;
    p.values = {0, 1};
    EXPECT_NE(decodeError(buildIlbm(p)).find("planes: 12"), std::string::npos);
    p.planes = 1;
    p.compression = 2;
    std::string file = buildIlbm(p);
    EXPECT_NE(decodeError(file).find("compression 2"), std::string::npos);
    std::string anim = "FORM" + test::be32(4) + "ANIM";
    EXPECT_NE(decodeError(anim).find("'ANIM' is not ILBM"), std::string::npos);
}

} // namespace
} // namespace rs
