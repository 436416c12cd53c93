#include "image/compare.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>

namespace rs {

Expected<ImageDifference> compareImages(const Image& a, const Image& b) {
    if (auto ok = checkImage(a); !ok) return makeError("first image: " + ok.error().message);
    if (auto ok = checkImage(b); !ok) return makeError("second image: " + ok.error().message);
    if (a.width != b.width || a.height != b.height) {
        return makeError("images differ in size: " + std::to_string(a.width) + "x" +
                         std::to_string(a.height) + " and " + std::to_string(b.width) + "x" +
                         std::to_string(b.height));
    }
    ImageDifference d;
    d.pixelCount = uint64_t{a.width} * a.height;
    const uint32_t channels = std::max(a.channels, b.channels);
    uint64_t squares = 0;
    for (uint32_t y = 0; y < a.height; ++y) {
        for (uint32_t x = 0; x < a.width; ++x) {
            const uint8_t* pa = a.pixel(x, y);
            const uint8_t* pb = b.pixel(x, y);
            bool differs = false;
            for (uint32_t c = 0; c < channels; ++c) {
                int va = c < a.channels ? pa[c] : 255;
                int vb = c < b.channels ? pb[c] : 255;
                int e = std::abs(va - vb);
                if (e == 0) continue;
                differs = true;
                squares += uint64_t(e * e);
                if (e > d.maxError) {
                    d.maxError = e;
                    d.maxErrorX = x;
                    d.maxErrorY = y;
                    d.maxErrorChannel = c;
                }
            }
            if (differs) ++d.differingPixels;
        }
    }
    double samples = double(d.pixelCount) * channels;
    d.rmse = std::sqrt(double(squares) / samples);
    d.rmseUnit = d.rmse / 255.0;
    d.psnr =
        squares == 0 ? std::numeric_limits<double>::infinity() : 20.0 * std::log10(255.0 / d.rmse);
    return d;
}

std::string describe(const ImageDifference& d) {
    if (d.identical()) return "identical (" + std::to_string(d.pixelCount) + " pixels)";
    static const char* const kChannelNames[] = {"red", "green", "blue", "alpha"};
    char text[256];
    std::snprintf(text, sizeof text,
                  "%llu of %llu pixels differ; RMSE %.4f (%.6f on 0..1), PSNR %.2f dB, largest "
                  "error %d in %s at (%u, %u)",
                  static_cast<unsigned long long>(d.differingPixels),
                  static_cast<unsigned long long>(d.pixelCount), d.rmse, d.rmseUnit, d.psnr,
                  d.maxError, kChannelNames[d.maxErrorChannel & 3], d.maxErrorX, d.maxErrorY);
    return text;
}

} // namespace rs
