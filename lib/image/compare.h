// image: how far apart two images are, for tests and for the renderer's --compare.
#pragma once

#include "base/expected.h"
#include "image/image.h"

#include <cstdint>
#include <string>

namespace rs {

struct ImageDifference {
    uint64_t pixelCount = 0;
    uint64_t differingPixels = 0; // pixels with at least one channel that differs
    double rmse = 0;              // root mean square channel error on the 0..255 scale
    double rmseUnit = 0;          // the same on the 0..1 scale
    double psnr = 0;              // dB against a peak of 255; +infinity for identical images
    int maxError = 0;             // largest absolute channel error, 0..255
    uint32_t maxErrorX = 0;       // where maxError first occurs (row-major order)
    uint32_t maxErrorY = 0;
    uint32_t maxErrorChannel = 0; // 0 red, 1 green, 2 blue, 3 alpha

    bool identical() const { return differingPixels == 0; }
};

// Both images must have the same width and height. An RGB image compared with an RGBA one
// counts as opaque (alpha 255); otherwise every channel is compared.
Expected<ImageDifference> compareImages(const Image& a, const Image& b);

// One line: "identical" or the measures above, for messages and --compare output.
std::string describe(const ImageDifference& difference);

} // namespace rs
