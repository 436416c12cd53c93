// render: renders one job of a mapped scene file to a picture, in parallel over rows with
// oneTBB. Every pixel depends only on the scene, the job and its own position, so the
// picture is bit-identical for any number of threads.
#pragma once

#include <cstdint>
#include <functional>

#include "image/image.h"
#include "render/shading.h"
#include "schema/scene_generated.h"

namespace rs::render {

struct RenderOptions {
    unsigned threads = 0; // 0: every core
    // Called with the fraction done (0..1), from whichever thread finished a row; at most a
    // few hundred times per render.
    std::function<void(double)> progress;
};

struct RenderStats {
    RayCounts rays;
    double seconds = 0.0;
    uint64_t pixels = 0;
};

// The job's picture at its full resolution; pixels outside the render box are black.
Image renderJob(const fb::SceneFile& file, uint32_t job, const RenderOptions& options,
                RenderStats* stats = nullptr);

} // namespace rs::render
