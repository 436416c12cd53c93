// Bad input: every truncation and every flipped byte of small files must give a clean error or
// a valid image, never a crash or a hang. Run this binary under the sanitizer build as well.
#include "base/files.h"
#include "clean_result.h"
#include "ilbm_builder.h"
#include "image/ilbm.h"
#include "netpbm_oracle.h"

#include <gtest/gtest.h>
#include <random>

namespace rs {
namespace {

using test::asBytes;
using test::expectCleanResult;

std::string smallPalette(int masking, int compression) {
    test::IlbmPicture p;
    p.width = 19;
    p.height = 4;
    p.planes = 3;
    p.masking = masking;
    p.compression = compression;
    p.transparentColour = 1;
    p.cmap = std::string("\x00\x00\x00\xff\x00\x00\x00\xff\x00\x00\x00\xff\x10\x20\x30", 15);
    p.camg = 0;
    p.chunksBeforeBody = {{"ANNO", "odd"}};
    for (uint32_t i = 0; i < p.width * p.height; ++i) {
        p.values.push_back(i % 5);
        p.opaque.push_back(i % 3 != 0);
    }
    return test::buildIlbm(p);
}

std::string smallHam() {
    test::IlbmPicture p;
    p.width = 9;
    p.height = 3;
    p.planes = 6;
    p.camg = 0x800;
    p.cmap = std::string(48, '\x40');
    for (uint32_t i = 0; i < p.width * p.height; ++i) p.values.push_back((i * 11) % 64 & 0x3F);
    for (uint32_t& v : p.values) {
        if ((v >> 4) == 0) v &= 0x0F; // keep indices inside the 16-entry CMAP
    }
    return test::buildIlbm(p);
}

std::string smallDeep() {
    Image image = Image::blank(21, 3);
    std::mt19937 random(3);
    for (size_t i = 0; i < image.pixels.size(); ++i)
        image.pixels[i] = i % 7 < 4 ? 9 : random() & 0xFF;
    return *encodeIlbm(image);
}

TEST(MalformedIlbm, EveryTruncation) {
    for (const std::string& file :
         {smallPalette(1, 1), smallPalette(2, 0), smallHam(), smallDeep()}) {
        ASSERT_TRUE(decodeIlbm(asBytes(file), "whole.iff").ok());
        for (size_t length = 0; length < file.size(); ++length) {
            std::string cut = file.substr(0, length);
            auto direct = decodeIlbm(asBytes(cut), "cut.iff");
            expectCleanResult(direct, "cut.iff");
            // Every cut loses BODY bytes or breaks the FORM size, so none may decode.
            EXPECT_FALSE(direct.ok()) << "length " << length;
            expectCleanResult(decodeImage(asBytes(cut), "cut.iff"), "cut.iff");
        }
    }
}

TEST(MalformedIlbm, EveryFlippedByte) {
    for (const std::string& file :
         {smallPalette(1, 1), smallPalette(2, 1), smallHam(), smallDeep()}) {
        for (size_t at = 0; at < file.size(); ++at) {
            for (uint8_t mask : {uint8_t(0xFF), uint8_t(0x80), uint8_t(0x01)}) {
                std::string bad = file;
                bad[at] = char(uint8_t(bad[at]) ^ mask);
                expectCleanResult(decodeIlbm(asBytes(bad), "flip.iff"), "flip.iff");
                expectCleanResult(decodeImage(asBytes(bad), "flip.iff"), "flip.iff");
            }
        }
    }
}

TEST(MalformedIlbm, RandomGarbageAfterHeader) {
    std::mt19937 random(99);
    std::string file = smallPalette(0, 1);
    for (int round = 0; round < 300; ++round) {
        std::string bad = file;
        for (size_t i = 12 + random() % 40; i < bad.size(); i += 1 + random() % 9) {
            bad[i] = char(random());
        }
        expectCleanResult(decodeIlbm(asBytes(bad), "noise.iff"), "noise.iff");
    }
}

TEST(MalformedIlbm, ZeroLengthFile) {
    test::TempDir tmp;
    std::string path = tmp.file("empty.iff");
    ASSERT_TRUE(writeFileAtomically(path, "").ok());
    auto image = readImage(path);
    ASSERT_FALSE(image.ok());
    EXPECT_NE(image.error().message.find(path), std::string::npos);
    EXPECT_NE(image.error().message.find("empty"), std::string::npos);
    EXPECT_FALSE(decodeIlbm({}, "empty.iff").ok());
}

TEST(MalformedIlbm, MissingFile) {
    auto image = readImage("/nonexistent/dir/pic.iff");
    ASSERT_FALSE(image.ok());
    EXPECT_NE(image.error().message.find("/nonexistent/dir/pic.iff"), std::string::npos);
}

TEST(MalformedIlbm, BodyTooShortForBmhd) {
    test::IlbmPicture p;
    p.width = 32;
    p.height = 10;
    p.planes = 24;
    p.values.assign(320, 0x123456);
    for (int compression : {0, 1}) {
        p.compression = compression;
        std::string file = test::buildIlbm(p);
        // Claim twice the rows: the BODY holds only half of what BMHD promises.
        std::string bmhd = test::bmhdData(p);
        size_t at = file.find(bmhd);
        ASSERT_NE(at, std::string::npos);
        file[at + 3] = 20;
        auto image = decodeIlbm(asBytes(file), "short.iff");
        ASSERT_FALSE(image.ok());
        EXPECT_NE(image.error().message.find("short.iff: truncated BODY"), std::string::npos)
            << image.error().message;
    }
}

TEST(MalformedIlbm, EmptyAndAbsurdSizes) {
    test::IlbmPicture p;
    p.width = 0;
    p.height = 0;
    p.planes = 1;
    auto empty = decodeIlbm(asBytes(test::buildIlbm(p)), "zero.iff");
    ASSERT_FALSE(empty.ok());
    EXPECT_NE(empty.error().message.find("empty image (0x0)"), std::string::npos)
        << empty.error().message;

    // 65535 x 65535 is over the 2^28-pixel limit: refused before anything is allocated.
    p.width = 1;
    p.height = 1;
    p.values = {1};
    std::string file = test::buildIlbm(p);
    std::string bmhd = test::bmhdData(p);
    size_t at = file.find(bmhd);
    for (int i = 0; i < 4; ++i) file[at + i] = char(0xFF);
    auto huge = decodeIlbm(asBytes(file), "huge.iff");
    ASSERT_FALSE(huge.ok());
    EXPECT_NE(huge.error().message.find("limit"), std::string::npos) << huge.error().message;

    // Under the limit but far more than the BODY could hold, even packed.
    file[at] = char(0x10);
    file[at + 2] = char(0x10);
    auto tooMuch = decodeIlbm(asBytes(file), "big.iff");
    ASSERT_FALSE(tooMuch.ok());
    EXPECT_NE(tooMuch.error().message.find("truncated BODY"), std::string::npos)
        << tooMuch.error().message;
}

TEST(MalformedIlbm, ChunkSizesAreCheckedAgainstTheForm) {
    std::string file = smallPalette(0, 1);
    // The FORM says more than the file holds.
    std::string longForm = file;
    longForm[7] = char(uint8_t(longForm[7]) + 2);
    auto r = decodeIlbm(asBytes(longForm), "a.iff");
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().message.find("truncated file"), std::string::npos) << r.error().message;
    // A chunk says more than its FORM holds.
    std::string longChunk = file;
    size_t cmap = longChunk.find("CMAP");
    longChunk[cmap + 6] = char(0x7F);
    r = decodeIlbm(asBytes(longChunk), "b.iff");
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().message.find("chunk 'CMAP'"), std::string::npos) << r.error().message;
    // A short BMHD.
    std::string form = "ILBM" + test::iffChunk("BMHD", std::string(10, '\1')) +
                       test::iffChunk("BODY", std::string(64, '\0'));
    r = decodeIlbm(asBytes(test::iffChunk("FORM", form)), "c.iff");
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().message.find("BMHD is 10 bytes"), std::string::npos) << r.error().message;
}

std::string fileBytes(const std::string& path) {
    auto data = readFile(path);
    return data ? *data : std::string();
}

TEST(MalformedOtherFormats, TruncatedAndFlippedPngTgaJpeg) {
    test::TempDir tmp;
    Image image = Image::blank(13, 7, 4);
    for (size_t i = 0; i < image.pixels.size(); ++i) image.pixels[i] = uint8_t(i * 13);
    for (auto [format, name] : {std::pair{ImageFormat::Png, "t.png"},
                                {ImageFormat::Tga, "t.tga"},
                                {ImageFormat::Jpeg, "t.jpg"}}) {
        SCOPED_TRACE(name);
        ASSERT_TRUE(writeImage(tmp.file(name), image, format).ok());
        std::string file = fileBytes(tmp.file(name));
        ASSERT_FALSE(file.empty());
        for (size_t length = 0; length < file.size(); length += 1 + length / 16) {
            expectCleanResult(decodeImage(asBytes(file.substr(0, length)), name), name);
        }
        for (size_t at = 0; at < file.size(); at += 1 + at / 32) {
            std::string bad = file;
            bad[at] = char(~bad[at]);
            expectCleanResult(decodeImage(asBytes(bad), name), name);
        }
    }
}

TEST(MalformedOtherFormats, GarbageIsAnUnknownFormat) {
    std::string garbage = "this is not a picture of any kind, just some words";
    auto image = decodeImage(asBytes(garbage), "words.bin");
    ASSERT_FALSE(image.ok());
    EXPECT_NE(image.error().message.find("words.bin"), std::string::npos);
    EXPECT_NE(image.error().message.find("unknown image format"), std::string::npos)
        << image.error().message;
}

} // namespace
} // namespace rs
