// tests/image: builds PNG files chunk by chunk from samples, with zlib but without libpng, so the
// decoder under test meets colour types, bit depths, palettes, tRNS and Adam7 interlacing that
// our encoder never writes, and files broken on purpose with correct CRCs.
#pragma once

#include "ilbm_builder.h"

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>
#include <zlib.h>

namespace rs::test {

inline std::string pngChunk(std::string_view type, std::string_view data) {
    std::string body = std::string(type) + std::string(data);
    uLong crc = crc32(0, reinterpret_cast<const Bytef*>(body.data()), uInt(body.size()));
    return be32(uint32_t(data.size())) + body + be32(uint32_t(crc));
}

struct PngPicture {
    uint32_t width = 1;
    uint32_t height = 1;
    int bitDepth = 8;
    int colourType = 2; // 0 grey, 2 RGB, 3 palette, 4 grey+alpha, 6 RGBA
    bool interlaced = false;
    std::optional<std::string> palette; // PLTE data
    std::optional<std::string> trns;    // tRNS data
    std::vector<uint32_t> samples;      // channels per pixel, rows top first
    std::string extraChunks;            // before IDAT, already framed
};

inline int pngChannels(int colourType) {
    switch (colourType) {
    case 0:
    case 3:
        return 1;
    case 4:
        return 2;
    case 2:
        return 3;
    default:
        return 4;
    }
}

inline std::string pngIhdr(const PngPicture& p) {
    std::string d = be32(p.width) + be32(p.height);
    d += {char(p.bitDepth), char(p.colourType), 0, 0, char(p.interlaced ? 1 : 0)};
    return d;
}

// The filtered (filter type 0) scanlines of the pixels at (x0 + i*dx, y0 + j*dy).
inline std::string pngScanlines(const PngPicture& p, uint32_t x0, uint32_t y0, uint32_t dx,
                                uint32_t dy) {
    int channels = pngChannels(p.colourType);
    std::string out;
    if (x0 >= p.width || y0 >= p.height) return out;
    for (uint32_t y = y0; y < p.height; y += dy) {
        out.push_back('\0');
        uint32_t bits = 0, pending = 0;
        for (uint32_t x = x0; x < p.width; x += dx) {
            for (int c = 0; c < channels; ++c) {
                uint32_t v = p.samples[(size_t{y} * p.width + x) * channels + c];
                if (p.bitDepth == 16) {
                    out += be16(v);
                } else if (p.bitDepth == 8) {
                    out.push_back(char(v));
                } else {
                    pending = pending << p.bitDepth | v;
                    bits += p.bitDepth;
                    if (bits == 8) {
                        out.push_back(char(pending));
                        bits = pending = 0;
                    }
                }
            }
        }
        if (bits) out.push_back(char(pending << (8 - bits)));
    }
    return out;
}

inline std::string pngImageData(const PngPicture& p) {
    if (!p.interlaced) return pngScanlines(p, 0, 0, 1, 1);
    // Adam7: the seven passes' starting columns, rows and steps (PNG specification, 8.2).
    const uint32_t pass[7][4] = {{0, 0, 8, 8}, {4, 0, 8, 8}, {0, 4, 4, 8}, {2, 0, 4, 4},
                                 {0, 2, 2, 4}, {1, 0, 2, 2}, {0, 1, 1, 2}};
    std::string out;
    for (const auto& s : pass) out += pngScanlines(p, s[0], s[1], s[2], s[3]);
    return out;
}

inline std::string zlibCompress(const std::string& raw) {
    uLongf size = compressBound(uLong(raw.size()));
    std::string out(size, '\0');
    compress2(reinterpret_cast<Bytef*>(out.data()), &size,
              reinterpret_cast<const Bytef*>(raw.data()), uLong(raw.size()), 9);
    out.resize(size);
    return out;
}

inline const std::string kPngSignature = "\x89PNG\r\n\x1a\n";

inline std::string buildPng(const PngPicture& p) {
    std::string out = kPngSignature + pngChunk("IHDR", pngIhdr(p)) + p.extraChunks;
    if (p.palette) out += pngChunk("PLTE", *p.palette);
    if (p.trns) out += pngChunk("tRNS", *p.trns);
    out += pngChunk("IDAT", zlibCompress(pngImageData(p)));
    out += pngChunk("IEND", "");
    return out;
}

} // namespace rs::test
