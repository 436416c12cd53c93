// tests/image: builds TGA files field by field (header, ID, colour map, raw or RLE pixels,
// footer), for the kinds our encoder never writes and for breaking on purpose. Independent of
// the codec under test.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace rs::test {

inline std::string le16(uint32_t v) {
    return {char(v & 0xFF), char(v >> 8 & 0xFF)};
}

struct TgaPicture {
    uint8_t imageType = 2; // 1, 2, 3; RLE adds 8
    uint16_t width = 1;
    uint16_t height = 1;
    uint8_t pixelBits = 24;
    uint8_t descriptor = 0; // 0x20 top first, 0x10 right to left, low bits alpha
    std::string id;
    bool colourMap = false;
    uint16_t mapFirst = 0;
    uint8_t mapEntryBits = 24;
    std::string mapData;             // entries as stored
    std::vector<std::string> pixels; // one stored pixel each, in file order
};

inline std::string tgaHeader(const TgaPicture& p) {
    std::string out;
    out.push_back(char(p.id.size()));
    out.push_back(p.colourMap ? 1 : 0);
    out.push_back(char(p.imageType));
    uint32_t entryBytes = (p.mapEntryBits + 7u) / 8u;
    out += le16(p.mapFirst) + le16(p.colourMap ? uint32_t(p.mapData.size() / entryBytes) : 0);
    out.push_back(char(p.colourMap ? p.mapEntryBits : 0));
    out += le16(0) + le16(0) + le16(p.width) + le16(p.height);
    out.push_back(char(p.pixelBits));
    out.push_back(char(p.descriptor));
    return out + p.id + (p.colourMap ? p.mapData : "");
}

// Runs of equal pixels become repeat packets, the rest literal packets; packets may cross
// rows, as many writers let them.
inline std::string tgaRle(const std::vector<std::string>& pixels) {
    std::string out;
    size_t i = 0;
    while (i < pixels.size()) {
        size_t run = 1;
        while (i + run < pixels.size() && run < 128 && pixels[i + run] == pixels[i]) ++run;
        if (run >= 2) {
            out.push_back(char(0x80 | (run - 1)));
            out += pixels[i];
            i += run;
            continue;
        }
        size_t end = i + 1;
        while (end < pixels.size() && end - i < 128 &&
               !(end + 1 < pixels.size() && pixels[end + 1] == pixels[end])) {
            ++end;
        }
        out.push_back(char(end - i - 1));
        for (size_t k = i; k < end; ++k) out += pixels[k];
        i = end;
    }
    return out;
}

inline std::string buildTga(const TgaPicture& p) {
    std::string out = tgaHeader(p);
    if (p.imageType & 8) return out + tgaRle(p.pixels);
    for (const std::string& pixel : p.pixels) out += pixel;
    return out;
}

} // namespace rs::test
