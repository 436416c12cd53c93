// render: renders one job of a mapped scene file to a picture, in parallel over rows with
// oneTBB. Every pixel depends only on the scene, the job and its own position, so the
// picture is bit-identical for any number of threads.
#pragma once

#include "image/image.h"
#include "render/shading.h"
#include "schema/scene_generated.h"

#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

namespace rs::render {

struct RenderOptions {
    unsigned threads = 0; // 0: every core
    // Called with the fraction done (0..1), from whichever thread finished a row; at most a
    // few hundred times per render.
    std::function<void(double)> progress;
    // Keys every random number (rsrun --seed).
    uint64_t seed = 0;
    // Override the job's ANTIALIAS and DISTRIB SOFTSHADOW (0: the job's own).
    uint32_t antialias = 0;
    uint32_t softShadow = 0;
    // Override the job's DISTRIB ... ADAPTIVE (rsrun --softshadow-mode).
    std::optional<bool> adaptiveSoftShadow;
    // A converged reference (rsrun --reference N): every pixel with N×N jittered samples, each
    // with its own point of the lens (when APERTURE > 0) and of every area light. 0 = off.
    uint32_t referenceSide = 0;
    // When given, receives one byte per pixel: 1 where the pixel was supersampled.
    std::vector<uint8_t>* sampleMap = nullptr;
    // Render at this time or shutter interval instead of the job's FROM/TO (rsrun --time).
    std::optional<double> timeFrom, timeTo;
    // Take the short paths the scene allows (ShaderOptions::shortcuts); tests turn them off to
    // check that they change nothing.
    bool shortcuts = true;
};

struct RenderStats {
    RayCounts rays;
    double seconds = 0.0;
    uint64_t pixels = 0;
    uint64_t supersampled = 0; // pixels that got ANTIALIAS's n×n sub-rays
};

// The job's picture at its full resolution; pixels outside the render box are black.
Image renderJob(const fb::SceneFile& file, uint32_t job, const RenderOptions& options,
                RenderStats* stats = nullptr);

} // namespace rs::render
