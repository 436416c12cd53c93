// PNG through libpng: every colour type and bit depth, palettes and tRNS, 16-bit rounding and
// Adam7, from files built sample by sample (png_builder.h), with the pixels worked out here.
#include "image/image.h"
#include "image/png.h"
#include "png_builder.h"

#include <gtest/gtest.h>
#include <random>

namespace rs {
namespace {

using test::asBytes;
using test::buildPng;
using test::PngPicture;

Image decoded(const PngPicture& picture) {
    std::string file = buildPng(picture);
    auto image = decodeImage(asBytes(file), "built.png");
    EXPECT_TRUE(image.ok()) << image.error().message;
    return image ? *image : Image{};
}

PngPicture randomPicture(uint32_t width, uint32_t height, int colourType, int bitDepth,
                         unsigned seed) {
    PngPicture p;
    p.width = width;
    p.height = height;
    p.colourType = colourType;
    p.bitDepth = bitDepth;
    std::mt19937 random(seed);
    size_t count = size_t{width} * height * test::pngChannels(colourType);
    for (size_t i = 0; i < count; ++i) p.samples.push_back(random() & ((1u << bitDepth) - 1));
    return p;
}

TEST(Png, GreyOfEveryDepthIsScaledToEightBitRgb) {
    for (int depth : {1, 2, 4, 8, 16}) {
        for (bool interlaced : {false, true}) {
            SCOPED_TRACE(std::to_string(depth) + (interlaced ? " interlaced" : ""));
            PngPicture p = randomPicture(13, 11, 0, depth, unsigned(depth));
            p.interlaced = interlaced;
            Image image = decoded(p);
            ASSERT_EQ(image.channels, 3u);
            uint32_t max = (1u << depth) - 1;
            for (uint32_t i = 0; i < 13 * 11; ++i) {
                uint32_t v = p.samples[i];
                uint8_t want = depth == 16 ? uint8_t((v + 128) / 257) : uint8_t(v * 255 / max);
                const uint8_t* px = image.pixels.data() + i * 3;
                ASSERT_EQ(px[0], want) << "pixel " << i << " sample " << v;
                ASSERT_EQ(px[1], want);
                ASSERT_EQ(px[2], want);
            }
        }
    }
}

TEST(Png, SixteenBitsRoundEveryValue) {
    // Every 16-bit value once, as grey and as the alpha of RGBA.
    PngPicture grey;
    grey.width = grey.height = 256;
    grey.colourType = 0;
    grey.bitDepth = 16;
    PngPicture rgba = grey;
    rgba.colourType = 6;
    for (uint32_t v = 0; v < 65536; ++v) {
        grey.samples.push_back(v);
        rgba.samples.insert(rgba.samples.end(), {65535 - v, v ^ 0x5A5A, 0, v});
    }
    Image g = decoded(grey), a = decoded(rgba);
    ASSERT_EQ(a.channels, 4u);
    for (uint32_t v = 0; v < 65536; ++v) {
        // v * 255 / 65535 rounded to nearest; v / 257 is never exactly halfway.
        uint8_t want = uint8_t((v * 255.0 / 65535.0) + 0.5);
        ASSERT_EQ(g.pixels[v * 3], want) << v;
        ASSERT_EQ(a.pixels[v * 4 + 3], want) << v;
        ASSERT_EQ(a.pixels[v * 4], uint8_t(((65535 - v) * 255.0 / 65535.0) + 0.5)) << v;
    }
}

TEST(Png, PaletteOfEveryDepthWithAndWithoutTrns) {
    for (int depth : {1, 2, 4, 8}) {
        for (bool withTrns : {false, true}) {
            SCOPED_TRACE(std::to_string(depth) + (withTrns ? " tRNS" : ""));
            PngPicture p = randomPicture(17, 5, 3, depth, unsigned(depth) + 40);
            p.interlaced = depth == 4;
            uint32_t entries = 1u << depth;
            std::string palette, trns;
            for (uint32_t i = 0; i < entries; ++i) {
                palette += {char(i * 7), char(255 - i), char(i * 31)};
            }
            // A tRNS shorter than the palette: the entries after it are opaque.
            for (uint32_t i = 0; i < (entries + 1) / 2; ++i) trns.push_back(char(i * 50 + 3));
            p.palette = palette;
            if (withTrns) p.trns = trns;
            Image image = decoded(p);
            ASSERT_EQ(image.channels, withTrns ? 4u : 3u);
            for (uint32_t i = 0; i < 17 * 5; ++i) {
                uint32_t index = p.samples[i];
                const uint8_t* px = image.pixels.data() + i * image.channels;
                ASSERT_EQ(px[0], uint8_t(index * 7)) << i;
                ASSERT_EQ(px[1], uint8_t(255 - index)) << i;
                ASSERT_EQ(px[2], uint8_t(index * 31)) << i;
                if (withTrns) {
                    uint8_t alpha = index < trns.size() ? uint8_t(trns[index]) : 255;
                    ASSERT_EQ(px[3], alpha) << i;
                }
            }
        }
    }
}

TEST(Png, TrnsColourKeyMakesGreyAndRgbTransparent) {
    for (int depth : {8, 16}) {
        SCOPED_TRACE(depth);
        PngPicture grey;
        grey.width = 4;
        grey.colourType = 0;
        grey.bitDepth = depth;
        uint32_t key = depth == 8 ? 77 : 0x4D4D;
        grey.samples = {key, key + 1, 0, key};
        grey.trns = test::be16(key);
        Image g = decoded(grey);
        ASSERT_EQ(g.channels, 4u);
        EXPECT_EQ(g.alpha(0, 0), 0);
        EXPECT_EQ(g.alpha(1, 0), 255);
        EXPECT_EQ(g.alpha(2, 0), 255);
        EXPECT_EQ(g.alpha(3, 0), 0);
        EXPECT_EQ(g.pixel(0, 0)[0], 77) << "colour under the key stays";

        PngPicture rgb;
        rgb.width = 3;
        rgb.colourType = 2;
        rgb.bitDepth = depth;
        uint32_t scale = depth == 8 ? 1 : 257;
        rgb.samples = {1 * scale, 2 * scale, 3 * scale, 1 * scale, 2 * scale,
                       4 * scale, 1 * scale, 2 * scale, 3 * scale};
        rgb.trns = test::be16(1 * scale) + test::be16(2 * scale) + test::be16(3 * scale);
        Image c = decoded(rgb);
        ASSERT_EQ(c.channels, 4u);
        EXPECT_EQ(c.alpha(0, 0), 0);
        EXPECT_EQ(c.alpha(1, 0), 255);
        EXPECT_EQ(c.alpha(2, 0), 0);
        EXPECT_EQ(c.pixel(1, 0)[2], 4);
    }
}

TEST(Png, GreyAlphaAndRgbaKeepStraightAlpha) {
    for (int depth : {8, 16}) {
        SCOPED_TRACE(depth);
        uint32_t scale = depth == 8 ? 1 : 257;
        PngPicture ga;
        ga.width = 2;
        ga.colourType = 4;
        ga.bitDepth = depth;
        ga.samples = {200 * scale, 0, 10 * scale, 100 * scale};
        Image g = decoded(ga);
        ASSERT_EQ(g.channels, 4u);
        EXPECT_EQ(g.pixel(0, 0)[1], 200) << "colour under zero alpha survives";
        EXPECT_EQ(g.alpha(0, 0), 0);
        EXPECT_EQ(g.pixel(1, 0)[2], 10);
        EXPECT_EQ(g.alpha(1, 0), 100);

        PngPicture rgba;
        rgba.width = 1;
        rgba.colourType = 6;
        rgba.bitDepth = depth;
        rgba.samples = {250 * scale, 128 * scale, 3 * scale, 1 * scale};
        Image c = decoded(rgba);
        ASSERT_EQ(c.channels, 4u);
        EXPECT_EQ(c.pixel(0, 0)[0], 250);
        EXPECT_EQ(c.pixel(0, 0)[1], 128);
        EXPECT_EQ(c.pixel(0, 0)[2], 3);
        EXPECT_EQ(c.alpha(0, 0), 1);
    }
}

TEST(Png, InterlacedDecodesLikeProgressive) {
    // Sizes below, at and above the 8x8 Adam7 block, so some passes are empty.
    for (auto [w, h] : {std::pair{1u, 1u}, {3u, 5u}, {8u, 8u}, {9u, 9u}, {17u, 3u}, {2u, 31u}}) {
        for (int colourType : {0, 2, 3, 4, 6}) {
            SCOPED_TRACE(std::to_string(w) + "x" + std::to_string(h) + " type " +
                         std::to_string(colourType));
            PngPicture p = randomPicture(w, h, colourType, colourType == 3 ? 2 : 8, w * h);
            if (colourType == 3)
                p.palette = std::string("\x01\x02\x03\x04\x05\x06\x07\x08\x09\x0a\x0b\x0c", 12);
            Image progressive = decoded(p);
            p.interlaced = true;
            Image interlaced = decoded(p);
            EXPECT_EQ(progressive.pixels, interlaced.pixels);
            EXPECT_EQ(progressive.channels, interlaced.channels);
        }
    }
}

TEST(Png, OurOutputIsEightBitWithOneCreatorText) {
    Image image = Image::blank(3, 2, 4);
    for (size_t i = 0; i < image.pixels.size(); ++i) image.pixels[i] = uint8_t(i * 11);
    auto file = encodePng(image);
    ASSERT_TRUE(file.ok()) << file.error().message;
    ASSERT_TRUE(looksLikePng(asBytes(*file)));
    EXPECT_EQ(uint8_t((*file)[24]), 8) << "bit depth";
    EXPECT_EQ(uint8_t((*file)[25]), 6) << "RGBA";
    EXPECT_NE(file->find(std::string("tEXtCreator\0RayStorm", 20)), std::string::npos);
    auto back = decodePng(asBytes(*file), "ours.png");
    ASSERT_TRUE(back.ok()) << back.error().message;
    EXPECT_EQ(back->pixels, image.pixels);
}

} // namespace
} // namespace rs
