// tests/image: builds IFF-ILBM files chunk by chunk, for inputs netpbm cannot make (EHB, odd
// chunk layouts) and for breaking on purpose. Independent of the encoder under test.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace rs::test {

inline std::string be16(uint32_t v) {
    return {char(v >> 8 & 0xFF), char(v & 0xFF)};
}
inline std::string be32(uint32_t v) {
    return be16(v >> 16) + be16(v & 0xFFFF);
}

// ID, size, data and the pad byte an odd size needs.
inline std::string iffChunk(std::string_view id, std::string_view data) {
    std::string out(id);
    out += be32(uint32_t(data.size()));
    out += data;
    if (data.size() & 1) out.push_back('\0');
    return out;
}

struct IlbmPicture {
    uint32_t width = 1;
    uint32_t height = 1;
    int planes = 1;
    int masking = 0;
    int compression = 0; // 0 or 1; 1 packs every plane-row as literal groups only
    uint32_t transparentColour = 0;
    std::optional<std::string> cmap; // RGB triples
    std::optional<uint32_t> camg;
    std::vector<uint32_t> values; // one per pixel, row by row
    std::vector<bool> opaque;     // the mask plane, for masking 1
    std::vector<std::pair<std::string, std::string>> chunksBeforeBody;
};

inline std::string bmhdData(const IlbmPicture& p) {
    std::string d = be16(p.width) + be16(p.height) + be32(0);
    d.push_back(char(p.planes));
    d.push_back(char(p.masking));
    d.push_back(char(p.compression));
    d.push_back('\0');
    d += be16(p.transparentColour);
    d += "\x0a\x0b";
    d += be16(p.width) + be16(p.height);
    return d;
}

inline std::string bodyData(const IlbmPicture& p) {
    size_t rowBytes = (size_t{p.width} + 15) / 16 * 2;
    std::string body;
    auto addRow = [&](auto bitOf) {
        std::string row(rowBytes, '\0');
        for (uint32_t x = 0; x < p.width; ++x) {
            if (bitOf(x)) row[x / 8] = char(row[x / 8] | (0x80 >> (x % 8)));
        }
        if (p.compression == 0) {
            body += row;
            return;
        }
        for (size_t i = 0; i < row.size(); i += 128) {
            size_t n = std::min<size_t>(128, row.size() - i);
            body.push_back(char(n - 1));
            body += row.substr(i, n);
        }
    };
    for (uint32_t y = 0; y < p.height; ++y) {
        size_t start = size_t{y} * p.width;
        for (int plane = 0; plane < p.planes; ++plane) {
            addRow([&](uint32_t x) { return (p.values[start + x] >> plane) & 1; });
        }
        if (p.masking == 1) addRow([&](uint32_t x) { return bool(p.opaque[start + x]); });
    }
    return body;
}

inline std::string buildIlbm(const IlbmPicture& p) {
    std::string form = "ILBM" + iffChunk("BMHD", bmhdData(p));
    if (p.cmap) form += iffChunk("CMAP", *p.cmap);
    if (p.camg) form += iffChunk("CAMG", be32(*p.camg));
    for (const auto& [id, data] : p.chunksBeforeBody) form += iffChunk(id, data);
    form += iffChunk("BODY", bodyData(p));
    return iffChunk("FORM", form);
}

inline std::span<const uint8_t> asBytes(std::string_view s) {
    return {reinterpret_cast<const uint8_t*>(s.data()), s.size()};
}

} // namespace rs::test
