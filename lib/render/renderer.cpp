#include "render/renderer.h"

#include <algorithm>
#include <atomic>
#include <chrono>

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "render/camera.h"

namespace rs::render {

Image renderJob(const fb::SceneFile& file, uint32_t jobIndex, const RenderOptions& options,
                RenderStats* stats) {
    auto start = std::chrono::steady_clock::now();
    const fb::Job& job = *file.jobs()->Get(jobIndex);
    const fb::Scene& scene = *file.scenes()->Get(job.scene());
    const fb::Camera& cam = *job.camera();
    Camera camera(glm::dvec3(toGlm(*cam.position())), glm::dvec3(toGlm(*cam.viewpoint())),
                  glm::dvec3(toGlm(*cam.viewup())), cam.fov_x(), cam.fov_y(), job.width(),
                  job.height());
    Shader shader(file, scene, job);

    // Pixels outside the render box keep the backdrop (or black).
    Image image = Image::blank(job.width(), job.height(), 3);
    for (uint32_t row = 0; row < job.height(); ++row)
        for (uint32_t x = 0; x < job.width(); ++x) toBytes(shader.backdropAt({x, row}), image.pixel(x, row));
    const uint32_t top = job.box_top(), bottom = job.box_bottom();
    const uint32_t left = job.box_left(), right = job.box_right();
    const uint32_t rows = bottom - top + 1;
    std::atomic<uint32_t> rowsDone{0};
    tbb::enumerable_thread_specific<RayCounts> counts;

    auto renderRows = [&](const tbb::blocked_range<uint32_t>& range) {
        RayCounts& local = counts.local();
        for (uint32_t row = range.begin(); row != range.end(); ++row) {
            for (uint32_t x = left; x <= right; ++x) {
                Color c = shader.primary(camera.pixelRay(x, row), {x, row}, local);
                toBytes(c, image.pixel(x, row));
            }
            uint32_t done = ++rowsDone;
            if (options.progress && (done == rows || done % std::max(1u, rows / 200) == 0))
                options.progress(double(done) / rows);
        }
    };
    tbb::task_arena arena(options.threads > 0 ? static_cast<int>(options.threads)
                                              : tbb::task_arena::automatic);
    arena.execute([&] {
        tbb::parallel_for(tbb::blocked_range<uint32_t>(top, bottom + 1, 1), renderRows);
    });

    if (stats) {
        *stats = RenderStats{};
        for (const RayCounts& c : counts) stats->rays += c;
        stats->pixels = uint64_t{rows} * (right - left + 1);
        stats->seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    }
    return image;
}

} // namespace rs::render
