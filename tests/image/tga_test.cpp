// TGA through our own codec: every image type, depth and origin, RLE packets across rows,
// colour maps that start past entry 0, and our output, from files built field by field
// (tga_builder.h) with the pixels worked out here.
#include "ilbm_builder.h"
#include "image/image.h"
#include "image/tga.h"
#include "tga_builder.h"

#include <gtest/gtest.h>

namespace rs {
namespace {

using test::asBytes;
using test::buildTga;
using test::le16;
using test::TgaPicture;

constexpr uint16_t kW = 5, kH = 3;

// The value of colour channel `c` of the pixel that belongs at (x, y) with row 0 at the top.
uint8_t expectedChannel(uint32_t x, uint32_t y, int c) {
    return uint8_t(x * 40 + y * 7 + c * 60);
}

// The stored pixels of a kW x kH picture in file order for the given origin bits.
template <class Store> std::vector<std::string> storedPixels(uint8_t descriptor, Store store) {
    std::vector<std::string> pixels;
    for (uint32_t row = 0; row < kH; ++row) {
        for (uint32_t column = 0; column < kW; ++column) {
            uint32_t x = descriptor & 0x10 ? kW - 1 - column : column;
            uint32_t y = descriptor & 0x20 ? row : kH - 1 - row;
            pixels.push_back(store(x, y));
        }
    }
    return pixels;
}

Image decoded(const TgaPicture& p) {
    std::string file = buildTga(p);
    auto image = decodeImage(asBytes(file), "built.tga");
    EXPECT_TRUE(image.ok()) << image.error().message;
    return image ? *image : Image{};
}

TEST(Tga, TrueColourOfEveryDepthOriginAndCompression) {
    for (uint8_t bits : {24, 32}) {
        for (uint8_t origin : {0x00, 0x10, 0x20, 0x30}) {
            for (bool rle : {false, true}) {
                SCOPED_TRACE(std::to_string(bits) + " bits, origin " + std::to_string(origin) +
                             (rle ? ", RLE" : ""));
                TgaPicture p;
                p.imageType = rle ? 10 : 2;
                p.width = kW;
                p.height = kH;
                p.pixelBits = bits;
                p.descriptor = uint8_t(origin | (bits == 32 ? 8 : 0));
                p.id = "an image ID to skip";
                p.pixels = storedPixels(origin, [&](uint32_t x, uint32_t y) {
                    std::string s = {char(expectedChannel(x, y, 2)), char(expectedChannel(x, y, 1)),
                                     char(expectedChannel(x, y, 0))};
                    if (bits == 32) s.push_back(char(expectedChannel(x, y, 3)));
                    return s;
                });
                Image image = decoded(p);
                ASSERT_EQ(image.width, kW);
                ASSERT_EQ(image.channels, bits == 32 ? 4u : 3u);
                for (uint32_t y = 0; y < kH; ++y) {
                    for (uint32_t x = 0; x < kW; ++x) {
                        for (uint32_t c = 0; c < image.channels; ++c) {
                            ASSERT_EQ(image.pixel(x, y)[c], expectedChannel(x, y, int(c)))
                                << x << "," << y << " channel " << c;
                        }
                    }
                }
            }
        }
    }
}

TEST(Tga, SixteenAndFifteenBitsRepeatTheHighBits) {
    for (uint8_t bits : {15, 16}) {
        for (bool rle : {false, true}) {
            SCOPED_TRACE(std::to_string(bits) + (rle ? " RLE" : ""));
            // Every 16-bit value once: 256 x 256, top row first.
            TgaPicture p;
            p.imageType = rle ? 10 : 2;
            p.width = p.height = 256;
            p.pixelBits = bits;
            p.descriptor = uint8_t(0x20 | (bits == 16 ? 1 : 0));
            for (uint32_t v = 0; v < 65536; ++v) p.pixels.push_back(le16(v));
            Image image = decoded(p);
            ASSERT_EQ(image.channels, 3u) << "the attribute bit is not alpha, as before";
            for (uint32_t v = 0; v < 65536; ++v) {
                const uint8_t* px = image.pixels.data() + v * 3;
                uint32_t r = v >> 10 & 31, g = v >> 5 & 31, b = v & 31;
                // 5 bits to 8 by repeating the top bits: the nearest of 255 * v / 31 but for
                // rounding ties, and 0 and 31 map to 0 and 255.
                ASSERT_EQ(px[0], uint8_t(r << 3 | r >> 2)) << v;
                ASSERT_EQ(px[1], uint8_t(g << 3 | g >> 2)) << v;
                ASSERT_EQ(px[2], uint8_t(b << 3 | b >> 2)) << v;
            }
            EXPECT_EQ(image.pixels[65535 * 3], 255);
        }
    }
}

TEST(Tga, GreyAndGreyWithAlpha) {
    for (bool rle : {false, true}) {
        for (uint8_t bits : {8, 16}) {
            SCOPED_TRACE(std::to_string(bits) + (rle ? " RLE" : ""));
            TgaPicture p;
            p.imageType = rle ? 11 : 3;
            p.width = kW;
            p.height = kH;
            p.pixelBits = bits;
            p.descriptor = bits == 16 ? 8 : 0;
            p.pixels = storedPixels(0, [&](uint32_t x, uint32_t y) {
                std::string s(1, char(expectedChannel(x, y, 0)));
                if (bits == 16) s.push_back(char(expectedChannel(x, y, 3)));
                return s;
            });
            Image image = decoded(p);
            ASSERT_EQ(image.channels, bits == 16 ? 4u : 3u);
            for (uint32_t y = 0; y < kH; ++y) {
                for (uint32_t x = 0; x < kW; ++x) {
                    uint8_t grey = expectedChannel(x, y, 0);
                    EXPECT_EQ(image.pixel(x, y)[0], grey);
                    EXPECT_EQ(image.pixel(x, y)[1], grey);
                    EXPECT_EQ(image.pixel(x, y)[2], grey);
                    if (bits == 16) {
                        EXPECT_EQ(image.alpha(x, y), expectedChannel(x, y, 3));
                    }
                }
            }
        }
    }
}

TEST(Tga, ColourMapsOfEveryEntrySizeStartingAnywhere) {
    for (uint8_t entryBits : {15, 16, 24, 32}) {
        for (uint16_t first : {0, 5}) {
            for (uint8_t indexBits : {8, 16}) {
                for (bool rle : {false, true}) {
                    SCOPED_TRACE(std::to_string(entryBits) + "-bit entries from " +
                                 std::to_string(first) + ", " + std::to_string(indexBits) +
                                 "-bit indices" + (rle ? ", RLE" : ""));
                    TgaPicture p;
                    p.imageType = rle ? 9 : 1;
                    p.width = kW;
                    p.height = kH;
                    p.pixelBits = indexBits;
                    p.colourMap = true;
                    p.mapFirst = first;
                    p.mapEntryBits = entryBits;
                    // Entry k: red k*9, green 200-k*3, blue k*5 (as 5-bit values for 15/16).
                    const uint32_t entries = 12;
                    for (uint32_t k = 0; k < entries; ++k) {
                        if (entryBits <= 16) {
                            p.mapData += le16(k << 10 | (31 - k) << 5 | k * 2);
                        } else {
                            p.mapData += {char(k * 5), char(200 - k * 3), char(k * 9)};
                            if (entryBits == 32) p.mapData.push_back(char(k));
                        }
                    }
                    auto entryOf = [&](uint32_t x, uint32_t y) { return (x + y * kW) % entries; };
                    p.pixels = storedPixels(0, [&](uint32_t x, uint32_t y) {
                        uint32_t index = first + entryOf(x, y);
                        return indexBits == 8 ? std::string(1, char(index)) : le16(index);
                    });
                    Image image = decoded(p);
                    ASSERT_EQ(image.channels, 3u) << "map alpha is dropped, as before";
                    for (uint32_t y = 0; y < kH; ++y) {
                        for (uint32_t x = 0; x < kW; ++x) {
                            uint32_t k = entryOf(x, y);
                            const uint8_t* px = image.pixel(x, y);
                            if (entryBits <= 16) {
                                auto five = [](uint32_t v) { return uint8_t(v << 3 | v >> 2); };
                                ASSERT_EQ(px[0], five(k));
                                ASSERT_EQ(px[1], five(31 - k));
                                ASSERT_EQ(px[2], five(k * 2));
                            } else {
                                ASSERT_EQ(px[0], uint8_t(k * 9));
                                ASSERT_EQ(px[1], uint8_t(200 - k * 3));
                                ASSERT_EQ(px[2], uint8_t(k * 5));
                            }
                        }
                    }
                }
            }
        }
    }
}

TEST(Tga, ColourMapBeforeTrueColourPixelsIsSkipped) {
    TgaPicture p;
    p.imageType = 2;
    p.colourMap = true;
    p.mapEntryBits = 24;
    p.mapData = std::string(9, '\x7f');
    p.pixels = {std::string("\x01\x02\x03", 3)};
    Image image = decoded(p);
    EXPECT_EQ(image.pixel(0, 0)[0], 3);
    EXPECT_EQ(image.pixel(0, 0)[2], 1);
}

TEST(Tga, OurOutputIsBottomFirstWithFooterAndReadsBack) {
    for (uint32_t channels : {3u, 4u}) {
        SCOPED_TRACE(channels);
        Image image = Image::blank(3, 2, channels);
        for (size_t i = 0; i < image.pixels.size(); ++i) image.pixels[i] = uint8_t(i * 13 + 1);
        auto file = encodeTga(image);
        ASSERT_TRUE(file.ok()) << file.error().message;
        const std::string& f = *file;
        ASSERT_EQ(f.size(), 18 + image.pixels.size() + 495 + 26);
        EXPECT_EQ(uint8_t(f[2]), 2);
        EXPECT_EQ(uint8_t(f[16]), channels * 8);
        EXPECT_EQ(uint8_t(f[17]), channels == 4 ? 8 : 0) << "bottom-left, alpha bits";
        // The first stored pixel is the bottom-left one, as B, G, R.
        EXPECT_EQ(uint8_t(f[18]), image.pixel(0, 1)[2]);
        EXPECT_EQ(uint8_t(f[20]), image.pixel(0, 1)[0]);
        EXPECT_EQ(f.substr(f.size() - 18), std::string("TRUEVISION-XFILE.\0", 18));
        size_t extension = 18 + image.pixels.size();
        EXPECT_EQ(uint8_t(f[extension + 494]), channels == 4 ? 3 : 0) << "alpha type";
        EXPECT_EQ(f.substr(extension + 426, 8), "RayStorm");
        auto back = decodeTga(asBytes(f), "ours.tga");
        ASSERT_TRUE(back.ok()) << back.error().message;
        EXPECT_EQ(back->pixels, image.pixels);
    }
    auto tooWide = encodeTga(Image::blank(70000, 1));
    ASSERT_FALSE(tooWide.ok());
    EXPECT_NE(tooWide.error().message.find("65535"), std::string::npos);
}

TEST(Tga, ReadByContentUnderAnUnknownExtension) {
    // Read by content: a TGA named without a telling extension is still TGA.
    TgaPicture p;
    p.pixels = {std::string("\x10\x20\x30", 3)};
    std::string file = buildTga(p);
    auto image = decodeImage(asBytes(file), "picture.dat");
    ASSERT_TRUE(image.ok()) << image.error().message;
    EXPECT_EQ(image->pixel(0, 0)[0], 0x30);
    // Cut short, it is still reported as the TGA it is.
    auto cut = decodeImage(asBytes(file.substr(0, file.size() - 1)), "picture.dat");
    ASSERT_FALSE(cut.ok());
    EXPECT_EQ(cut.error().message.rfind("picture.dat: truncated file", 0), 0u)
        << cut.error().message;
}

} // namespace
} // namespace rs
