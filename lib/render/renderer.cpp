#include "render/renderer.h"
#include "math/tolerances.h"

#include "render/camera.h"
#include "render/sampling.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

namespace rs::render {

namespace {

// The contrast test of spec 4.2 on the 5-pixel cross around (x, y) of the first pass: in any
// channel, (max − min)/(max + min) above that channel's threshold.
bool highContrast(const Image& first, uint32_t x, uint32_t y, const glm::vec3& threshold) {
    const uint8_t* cross[5] = {first.pixel(x, y), first.pixel(x - 1, y), first.pixel(x + 1, y),
                               first.pixel(x, y - 1), first.pixel(x, y + 1)};
    for (int c = 0; c < 3; ++c) {
        int lo = 255, hi = 0;
        for (const uint8_t* p : cross) lo = std::min<int>(lo, p[c]), hi = std::max<int>(hi, p[c]);
        if (hi + lo > 0 && float(hi - lo) / float(hi + lo) > threshold[c]) return true;
    }
    return false;
}

} // namespace

Image renderJob(const fb::SceneFile& file, uint32_t jobIndex, const RenderOptions& options,
                RenderStats* stats) {
    auto start = std::chrono::steady_clock::now();
    const fb::Job& job = *file.jobs()->Get(jobIndex);
    const fb::Scene& scene = *file.scenes()->Get(job.scene());
    const fb::Camera& cam = *job.camera();
    Camera camera(glm::dvec3(toGlm(*cam.position())), glm::dvec3(toGlm(*cam.viewpoint())),
                  glm::dvec3(toGlm(*cam.viewup())), cam.fov_x(), cam.fov_y(), job.width(),
                  job.height());
    const double timeFrom = options.timeFrom.value_or(job.time_from());
    const double timeTo = options.timeTo.value_or(options.timeFrom ? timeFrom : job.time_to());
    const bool reference = options.referenceSide > 0;
    const uint32_t n = reference               ? options.referenceSide
                       : options.antialias > 0 ? options.antialias
                                               : job.antialias()->samples();
    LightSampling lightSampling;
    lightSampling.side = options.softShadow > 0 ? options.softShadow : job.distrib_softshadow();
    lightSampling.jitter = job.world()->random_jitter();
    lightSampling.adaptive = options.adaptiveSoftShadow.value_or(job.softshadow_adaptive());
    lightSampling.seed = options.seed;
    lightSampling.referenceSide = options.referenceSide;
    ShaderOptions shaderOptions;
    shaderOptions.shortcuts = options.shortcuts;
    Shader shader(file, scene, job, lightSampling, shaderOptions);

    // Motion blur (spec 4.5): DISTRIB SAMPLES m gives m² times over the shutter interval, at
    // even steps from FROM to TO, or one random time in each of m² even slots with RANDJIT.
    // Only worth it when something moves.
    const uint32_t timeSamples = job.distrib_samples() * job.distrib_samples();
    const bool blur = timeSamples > 1 && timeTo > timeFrom && shader.hasActors();
    const glm::dvec3 eye0(toGlm(*cam.position())), look0(toGlm(*cam.viewpoint())),
        up(toGlm(*cam.viewup()));
    const int32_t eyeActor = cam.position_actor(), lookActor = cam.viewpoint_actor();
    // The camera as its actors have moved it; unchanged when that would leave it degenerate.
    auto cameraAt = [&](const ScenePose& pose) {
        glm::dvec3 eye = eye0, look = look0;
        if (const ActorPose* a = pose.of(eyeActor)) eye = glm::dvec3(a->toWorld(glm::vec3(eye0)));
        if (const ActorPose* a = pose.of(lookActor))
            look = glm::dvec3(a->toWorld(glm::vec3(look0)));
        glm::dvec3 dir = look - eye;
        if (glm::length(dir) <= 0 ||
            glm::length(glm::cross(glm::normalize(dir), glm::normalize(up))) <
                tolerance::kParallelSine)
            return camera;
        return Camera(eye, look, up, cam.fov_x(), cam.fov_y(), job.width(), job.height());
    };
    ScenePose staticPose;
    shader.poseAt(timeFrom, staticPose);
    const Camera staticCamera = cameraAt(staticPose);
    tbb::enumerable_thread_specific<ScenePose> scratchPoses;

    // Depth of field needs the sub-rays of antialiasing (spec 4.4); a reference always has them.
    const double aperture = cam.aperture();
    const bool lens = aperture > 0.0 && (n > 1 || reference);
    const bool jitter = job.world()->random_jitter() || reference;

    // Pixels outside the render box keep the backdrop (or black).
    Image image = Image::blank(job.width(), job.height(), 3);
    for (uint32_t row = 0; row < job.height(); ++row)
        for (uint32_t x = 0; x < job.width(); ++x)
            toBytes(shader.backdropAt({x, row, 0}), image.pixel(x, row));

    const uint32_t top = job.box_top(), bottom = job.box_bottom();
    const uint32_t left = job.box_left(), right = job.box_right();
    const uint32_t rows = bottom - top + 1;
    const bool supersampling = n > 1;
    const bool everyPixel = reference || lens;
    std::atomic<uint32_t> rowsDone{0};
    const uint32_t progressRows = supersampling && !everyPixel ? 2 * rows : rows;
    auto rowFinished = [&] {
        uint32_t done = ++rowsDone;
        if (options.progress &&
            (done == progressRows || done % std::max(1u, progressRows / 200) == 0))
            options.progress(double(done) / progressRows);
    };
    tbb::enumerable_thread_specific<RayCounts> counts;
    tbb::task_arena arena(options.threads > 0 ? static_cast<int>(options.threads)
                                              : tbb::task_arena::automatic);
    auto forRows = [&](auto&& body) {
        arena.execute([&] {
            tbb::parallel_for(tbb::blocked_range<uint32_t>(top, bottom + 1, 1),
                              [&](const auto& range) {
                                  RayCounts& local = counts.local();
                                  for (uint32_t row = range.begin(); row != range.end(); ++row) {
                                      body(row, local);
                                      rowFinished();
                                  }
                              });
        });
    };

    // A primary sample: one ray at the render's time, or the average over the shutter's time
    // samples, each with everything (the camera too) where its actors have it then.
    auto overTime = [&](uint32_t x, uint32_t row, uint32_t s, ScenePose& scratch, RayCounts& local,
                        auto&& makeRay) -> glm::dvec3 {
        if (!blur)
            return glm::dvec3(
                shader.primary(makeRay(staticCamera), {x, row, s}, local, &staticPose));
        glm::dvec3 sum(0.0);
        for (uint32_t k = 0; k < timeSamples; ++k) {
            double slot =
                jitter ? (k + random01(options.seed, x, row, s * 64 + k, 0, SampleUse::Time)) /
                             timeSamples
                       : double(k) / (timeSamples - 1);
            shader.poseAt(timeFrom + slot * (timeTo - timeFrom), scratch);
            Camera moved = cameraAt(scratch);
            sum += glm::dvec3(
                shader.primary(makeRay(moved), {x, row, s * timeSamples + k}, local, &scratch));
        }
        return sum / double(timeSamples);
    };

    // First pass: one ray through each pixel's integer coordinate.
    if (!everyPixel) {
        forRows([&](uint32_t row, RayCounts& local) {
            ScenePose& scratch = scratchPoses.local();
            for (uint32_t x = left; x <= right; ++x) {
                double cy = double(job.height()) - 1.0 - row;
                glm::dvec3 c = overTime(x, row, 0, scratch, local,
                                        [&](const Camera& c) { return c.ray(x, cy); });
                toBytes(Color(c), image.pixel(x, row));
            }
        });
    }

    // Which pixels get n×n sub-rays (spec 4.2): the box's first and last rows and columns, and
    // every pixel whose cross has high contrast together with its four neighbours. The test
    // reads the first pass only, so the choice does not depend on the order of work.
    std::vector<uint8_t> marked(size_t{job.width()} * job.height(), 0);
    auto mark = [&](uint32_t x, uint32_t y) {
        if (x >= left && x <= right && y >= top && y <= bottom)
            marked[size_t{y} * job.width() + x] = 1;
    };
    if (supersampling) {
        if (everyPixel) {
            for (uint32_t y = top; y <= bottom; ++y)
                for (uint32_t x = left; x <= right; ++x) mark(x, y);
        } else {
            const glm::vec3 threshold = toGlm(*job.antialias()->contrast());
            for (uint32_t y = top; y <= bottom; ++y)
                for (uint32_t x = left; x <= right; ++x) {
                    bool edge = y == top || y == bottom || x == left || x == right;
                    if (edge) {
                        mark(x, y);
                    } else if (highContrast(image, x, y, threshold)) {
                        mark(x, y), mark(x - 1, y), mark(x + 1, y), mark(x, y - 1), mark(x, y + 1);
                    }
                }
        }
    }

    if (supersampling) {
        // Sub-rays at the centres of an n×n grid of width W around the pixel, weighted by a
        // gaussian (σ = 1 pixel) normalised to 1. The original placed them at the cells'
        // corners while weighting them as if centred; we centre them (docs/compatibility.md).
        const double width = job.antialias()->filter_width();
        std::vector<double> offsets(n), weights(size_t{n} * n);
        double total = 0.0;
        for (uint32_t i = 0; i < n; ++i) offsets[i] = -width / 2 + (i + 0.5) * width / n;
        for (uint32_t j = 0; j < n; ++j)
            for (uint32_t i = 0; i < n; ++i) {
                double w = std::exp(-0.5 * (offsets[i] * offsets[i] + offsets[j] * offsets[j]));
                weights[size_t{j} * n + i] = w;
                total += w;
            }
        for (double& w : weights) w /= total;
        forRows([&](uint32_t row, RayCounts& local) {
            ScenePose& scratch = scratchPoses.local();
            for (uint32_t x = left; x <= right; ++x) {
                if (!marked[size_t{row} * job.width() + x]) continue;
                glm::dvec3 sum(0.0);
                double cy = double(job.height()) - 1.0 - row;
                // Without RANDJIT the seed changes nothing, the lens pairing included.
                const uint64_t lensKey = pixelKey(jitter ? options.seed : 0, x, row);
                for (uint32_t j = 0; j < n; ++j)
                    for (uint32_t i = 0; i < n; ++i) {
                        uint32_t s = j * n + i;
                        double px = x + offsets[i], py = cy + offsets[j];
                        auto makeRay = [&](const Camera& c) {
                            if (!lens) return c.ray(px, py);
                            glm::dvec2 l = lensPoint(i, j, n, lensKey, jitter);
                            return c.lensRay(px, py, l.x, l.y, aperture, cam.focal_distance());
                        };
                        sum += weights[s] * overTime(x, row, s, scratch, local, makeRay);
                    }
                toBytes(Color(sum), image.pixel(x, row));
            }
        });
    }

    if (options.sampleMap) *options.sampleMap = marked;
    if (stats) {
        *stats = RenderStats{};
        for (const RayCounts& c : counts) stats->rays += c;
        stats->pixels = uint64_t{rows} * (right - left + 1);
        stats->supersampled = static_cast<uint64_t>(std::count(marked.begin(), marked.end(), 1));
        stats->seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    }
    return image;
}

} // namespace rs::render
