// Bad PNG and TGA input for our own readers: every truncation, lengths that lie, sizes over
// the pixel limit or beyond what the bytes can hold. A clean error naming the input or a valid
// image, never a crash, a hang or an allocation the file cannot justify. Runs under the
// sanitizers too.
#include "clean_result.h"
#include "image/image.h"
#include "image/png.h"
#include "image/tga.h"
#include "png_builder.h"
#include "tga_builder.h"

#include <chrono>
#include <gtest/gtest.h>

namespace rs {
namespace {

using test::asBytes;
using test::expectCleanResult;

std::vector<test::PngPicture> smallPngs() {
    std::vector<test::PngPicture> pictures;
    for (auto [type, depth] : {std::pair{0, 1}, {0, 16}, {2, 8}, {3, 4}, {4, 8}, {6, 16}}) {
        test::PngPicture p;
        p.width = 7;
        p.height = 5;
        p.colourType = type;
        p.bitDepth = depth;
        p.interlaced = depth != 8;
        size_t count = size_t{7} * 5 * test::pngChannels(type);
        for (size_t i = 0; i < count; ++i) p.samples.push_back((i * 37) & ((1u << depth) - 1));
        if (type == 3) p.palette = std::string(48, '\x40');
        if (type == 3) p.trns = std::string("\x10\x20", 2);
        pictures.push_back(p);
    }
    return pictures;
}

void expectError(const Expected<Image>& result, const std::string& name, const std::string& what) {
    ASSERT_FALSE(result.ok()) << "decoded a bad " << name;
    EXPECT_EQ(result.error().message.rfind(name + ": ", 0), 0u) << result.error().message;
    EXPECT_NE(result.error().message.find(what), std::string::npos) << result.error().message;
}

// IHDR patched and its CRC made right again, so libpng reads the lie instead of a bad CRC.
std::string withIhdr(std::string file, uint32_t width, uint32_t height, int depth, int type) {
    std::string data = test::be32(width) + test::be32(height);
    data += {char(depth), char(type), 0, 0, 0};
    return file.replace(8, 25, test::pngChunk("IHDR", data));
}

TEST(MalformedPng, EveryTruncation) {
    for (const test::PngPicture& picture : smallPngs()) {
        std::string file = test::buildPng(picture);
        ASSERT_TRUE(decodePng(asBytes(file), "whole.png").ok());
        size_t iend = file.size() - 12;
        for (size_t length = 0; length < file.size(); ++length) {
            auto result = decodeImage(asBytes(file.substr(0, length)), "cut.png");
            expectCleanResult(result, "cut.png");
            // Everything up to the end of IDAT is needed; only IEND may go missing.
            if (length < iend) {
                EXPECT_FALSE(result.ok()) << "length " << length;
            }
        }
    }
}

TEST(MalformedPng, EveryFlippedByte) {
    for (const test::PngPicture& picture : smallPngs()) {
        std::string file = test::buildPng(picture);
        for (size_t at = 0; at < file.size(); ++at) {
            for (uint8_t mask : {uint8_t(0xFF), uint8_t(0x80), uint8_t(0x01)}) {
                std::string bad = file;
                bad[at] = char(uint8_t(bad[at]) ^ mask);
                expectCleanResult(decodeImage(asBytes(bad), "flip.png"), "flip.png");
            }
        }
    }
}

TEST(MalformedPng, ChunkLengthsThatLie) {
    std::string file = test::buildPng(smallPngs()[2]);
    size_t idat = file.find("IDAT") - 4;
    for (uint32_t length : {0x7FFFFFF0u, 0xFFFFFFFFu, 0x00100000u}) {
        std::string bad = file;
        bad.replace(idat, 4, test::be32(length));
        expectError(decodeImage(asBytes(bad), "length.png"), "length.png", "");
    }
    std::string badCrc = file;
    size_t crc = file.find("IEND") - 8;
    badCrc[crc] = char(badCrc[crc] ^ 0x55);
    expectError(decodeImage(asBytes(badCrc), "crc.png"), "crc.png", "CRC");
}

TEST(MalformedPng, SizesOverTheLimitOrBeyondTheData) {
    std::string file = test::buildPng(smallPngs()[2]);
    expectError(decodePng(asBytes(withIhdr(file, 65536, 65536, 8, 2)), "huge.png"), "huge.png",
                "larger than the limit");
    expectError(decodePng(asBytes(withIhdr(file, 0x7FFFFFFF, 1, 8, 2)), "wide.png"), "wide.png",
                "larger than the limit");
    // Exactly at the limit, but 100 bytes cannot inflate to a gigabyte: refused at once.
    auto start = std::chrono::steady_clock::now();
    expectError(decodePng(asBytes(withIhdr(file, 16384, 16384, 8, 6)), "short.png"), "short.png",
                "cannot hold");
    EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(1));
    expectError(decodePng(asBytes(withIhdr(file, 0, 5, 8, 2)), "zero.png"), "zero.png", "");
    expectError(decodePng(asBytes(withIhdr(file, 7, 5, 4, 2)), "depth.png"), "depth.png", "");
    expectError(decodePng(asBytes(withIhdr(file, 7, 5, 8, 5)), "type.png"), "type.png", "");
}

TEST(MalformedPng, BrokenImageData) {
    test::PngPicture p = smallPngs()[2];
    std::string noIdat =
        test::kPngSignature + test::pngChunk("IHDR", test::pngIhdr(p)) + test::pngChunk("IEND", "");
    expectError(decodeImage(asBytes(noIdat), "noidat.png"), "noidat.png", "");
    std::string notZlib = test::kPngSignature + test::pngChunk("IHDR", test::pngIhdr(p)) +
                          test::pngChunk("IDAT", std::string(40, 'x')) + test::pngChunk("IEND", "");
    expectError(decodeImage(asBytes(notZlib), "zlib.png"), "zlib.png", "");
    // Valid zlib, too few rows.
    test::PngPicture shorter = p;
    shorter.height = 2;
    std::string fewRows = test::kPngSignature + test::pngChunk("IHDR", test::pngIhdr(p)) +
                          test::pngChunk("IDAT", test::zlibCompress(test::pngImageData(shorter))) +
                          test::pngChunk("IEND", "");
    expectError(decodeImage(asBytes(fewRows), "rows.png"), "rows.png", "");
    // A palette picture without PLTE.
    test::PngPicture noPalette = smallPngs()[3];
    noPalette.palette.reset();
    noPalette.trns.reset();
    expectError(decodeImage(asBytes(test::buildPng(noPalette)), "plte.png"), "plte.png", "");
}

test::TgaPicture smallTga(uint8_t type, uint8_t bits) {
    test::TgaPicture p;
    p.imageType = type;
    p.width = 9;
    p.height = 4;
    p.pixelBits = bits;
    p.id = "id";
    uint32_t bytes = (bits + 7u) / 8u;
    if ((type & 7) == 1) {
        p.colourMap = true;
        p.mapEntryBits = 24;
        p.mapFirst = 2;
        for (int i = 0; i < 6; ++i) p.mapData += {char(i), char(i * 2), char(i * 3)};
    }
    for (uint32_t i = 0; i < 36; ++i) {
        std::string pixel;
        for (uint32_t b = 0; b < bytes; ++b) pixel.push_back(char(i / 3 + b));
        if (p.colourMap) pixel = std::string(1, char(2 + i / 7 % 6));
        p.pixels.push_back(pixel);
    }
    return p;
}

std::vector<test::TgaPicture> smallTgas() {
    return {smallTga(2, 24), smallTga(10, 32), smallTga(10, 16), smallTga(9, 8),
            smallTga(3, 8),  smallTga(11, 16), smallTga(1, 8)};
}

TEST(MalformedTga, EveryTruncation) {
    for (const test::TgaPicture& picture : smallTgas()) {
        std::string file = test::buildTga(picture);
        ASSERT_TRUE(decodeTga(asBytes(file), "whole.tga").ok());
        for (size_t length = 0; length < file.size(); ++length) {
            auto result = decodeTga(asBytes(file.substr(0, length)), "cut.tga");
            expectCleanResult(result, "cut.tga");
            EXPECT_FALSE(result.ok()) << "length " << length;
            expectCleanResult(decodeImage(asBytes(file.substr(0, length)), "cut.tga"), "cut.tga");
        }
    }
}

TEST(MalformedTga, EveryFlippedByte) {
    for (const test::TgaPicture& picture : smallTgas()) {
        std::string file = test::buildTga(picture);
        for (size_t at = 0; at < file.size(); ++at) {
            for (uint8_t mask : {uint8_t(0xFF), uint8_t(0x80), uint8_t(0x01)}) {
                std::string bad = file;
                bad[at] = char(uint8_t(bad[at]) ^ mask);
                expectCleanResult(decodeTga(asBytes(bad), "flip.tga"), "flip.tga");
            }
        }
    }
}

TEST(MalformedTga, HeadersThatBreakTheRules) {
    auto patched = [](size_t at, uint8_t value) {
        std::string file = test::buildTga(smallTga(2, 24));
        file[at] = char(value);
        return file;
    };
    expectError(decodeTga(asBytes(patched(1, 2)), "a.tga"), "a.tga", "colour map type 2");
    expectError(decodeTga(asBytes(patched(2, 4)), "b.tga"), "b.tga", "image type 4");
    expectError(decodeTga(asBytes(patched(2, 0)), "c.tga"), "c.tga", "no image");
    expectError(decodeTga(asBytes(patched(16, 12)), "d.tga"), "d.tga", "12 bits per pixel");
    expectError(decodeTga(asBytes(patched(2, 1)), "e.tga"), "e.tga", "without a colour map");
    expectError(decodeTga(asBytes(std::string(17, '\0')), "f.tga"), "f.tga", "18-byte header");
    std::string zero = test::buildTga(smallTga(2, 24));
    zero[12] = zero[13] = 0;
    expectError(decodeTga(asBytes(zero), "g.tga"), "g.tga", "no pixels");
}

TEST(MalformedTga, LengthsAreCheckedAgainstTheData) {
    // 65535 x 65535 is over the limit; 16384 x 16384 is at it, but a few bytes cannot hold it,
    // raw or even as RLE packets of 128 pixels: refused before the pixels are allocated.
    for (uint8_t type : {2, 10}) {
        test::TgaPicture p = smallTga(type, 24);
        p.width = p.height = 65535;
        expectError(decodeTga(asBytes(test::buildTga(p)), "huge.tga"), "huge.tga",
                    "larger than the limit");
        p.width = p.height = 16384;
        auto start = std::chrono::steady_clock::now();
        expectError(decodeTga(asBytes(test::buildTga(p)), "short.tga"), "short.tga",
                    "truncated file");
        EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(1));
    }
    // An RLE packet that runs past the last pixel.
    test::TgaPicture run = smallTga(10, 24);
    std::string file = test::tgaHeader(run) + "\xFF" + "abc";
    expectError(decodeTga(asBytes(file), "run.tga"), "run.tga", "runs past");
    // A colour map longer than the file, and an index outside the map.
    test::TgaPicture map = smallTga(1, 8);
    std::string longMap = test::buildTga(map);
    longMap[5] = char(0xFF);
    longMap[6] = char(0x7F);
    expectError(decodeTga(asBytes(longMap), "map.tga"), "map.tga", "colour map need");
    map.pixels[3] = std::string(1, char(1));
    expectError(decodeTga(asBytes(test::buildTga(map)), "index.tga"), "index.tga",
                "colour index 1 is outside the colour map (entries 2 to 7)");
}

} // namespace
} // namespace rs
