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

// The contrast test of docs/sampling.md, "Adaptive supersampling (ANTIALIAS)", on the 5-pixel cross
// around (x, y) of the first pass: in any channel, (max − min)/(max + min) above that channel's
// threshold.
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

// A render this small (primary samples of the box, at most) is done on the calling thread:
// starting worker threads would cost more than it saves (an 8×8 frame took twice as long).
constexpr uint64_t kSamplesForThreads = 4096;

int threadsFor(const RenderOptions& options, const fb::Job& job, uint32_t n) {
    if (options.threads > 0) return static_cast<int>(options.threads);
    uint64_t samples = uint64_t{job.box_right() - job.box_left() + 1} *
                       (job.box_bottom() - job.box_top() + 1) * n * n * job.distrib_samples() *
                       job.distrib_samples();
    return samples < kSamplesForThreads ? 1 : tbb::task_arena::automatic;
}

// One render job: its settings worked out once, then the passes (renderJob at the end).
class JobRender {
  public:
    JobRender(const fb::SceneFile& file, uint32_t jobIndex, const RenderOptions& options)
        : options_(options), job_(*file.jobs()->Get(jobIndex)), cam_(*job_.camera()),
          camera_(glm::dvec3(toGlm(*cam_.position())), glm::dvec3(toGlm(*cam_.viewpoint())),
                  glm::dvec3(toGlm(*cam_.viewup())), cam_.fov_x(), cam_.fov_y(), job_.width(),
                  job_.height()),
          timeFrom_(options.timeFrom.value_or(job_.time_from())),
          timeTo_(options.timeTo.value_or(options.timeFrom ? timeFrom_ : job_.time_to())),
          reference_(options.referenceSide > 0),
          n_(reference_              ? options.referenceSide
             : options.antialias > 0 ? options.antialias
                                     : job_.antialias()->samples()),
          shader_(file, *file.scenes()->Get(job_.scene()), job_, lightSampling(),
                  ShaderOptions{options.shortcuts}),
          top_(job_.box_top()), bottom_(job_.box_bottom()), left_(job_.box_left()),
          right_(job_.box_right()), arena_(threadsFor(options, job_, n_)) {
        // Motion blur (docs/animation.md, "Motion blur"): DISTRIB SAMPLES m gives m² times over
        // the shutter interval, at even steps from FROM to TO, or one random time in each of m²
        // even slots with RANDJIT. Only worth it when something moves.
        timeSamples_ = job_.distrib_samples() * job_.distrib_samples();
        blur_ = timeSamples_ > 1 && timeTo_ > timeFrom_ && shader_.hasActors();
        shader_.poseAt(timeFrom_, staticPose_);
        staticCamera_ = cameraAt(staticPose_);
        // Depth of field needs the sub-rays of antialiasing (docs/sampling.md, "Depth of
        // field"); a reference always has them.
        aperture_ = cam_.aperture();
        lens_ = aperture_ > 0.0 && (n_ > 1 || reference_);
        jitter_ = job_.world()->random_jitter() || reference_;
        everyPixel_ = reference_ || lens_;
        const uint32_t rows = bottom_ - top_ + 1;
        progressRows_ = n_ > 1 && !everyPixel_ ? 2 * rows : rows;
    }

    Image render(RenderStats* stats) {
        auto start = std::chrono::steady_clock::now();
        // Pixels outside the render box keep the backdrop (or black).
        Image image = Image::blank(job_.width(), job_.height(), 3);
        for (uint32_t row = 0; row < job_.height(); ++row)
            for (uint32_t x = 0; x < job_.width(); ++x)
                toBytes(shader_.backdropAt({x, row, 0}), image.pixel(x, row));
        if (!everyPixel_) firstPass(image);
        std::vector<uint8_t> marked = supersampledPixels(image);
        if (n_ > 1) supersample(image, marked);
        if (options_.sampleMap) *options_.sampleMap = marked;
        if (stats) {
            *stats = RenderStats{};
            for (const RayCounts& c : counts_) stats->rays += c;
            stats->pixels = uint64_t{bottom_ - top_ + 1} * (right_ - left_ + 1);
            stats->supersampled =
                static_cast<uint64_t>(std::count(marked.begin(), marked.end(), 1));
            stats->seconds =
                std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        }
        return image;
    }

  private:
    LightSampling lightSampling() const {
        LightSampling ls;
        ls.side = options_.softShadow > 0 ? options_.softShadow : job_.distrib_softshadow();
        ls.jitter = job_.world()->random_jitter();
        ls.adaptive = options_.adaptiveSoftShadow.value_or(job_.softshadow_adaptive());
        ls.seed = options_.seed;
        ls.referenceSide = options_.referenceSide;
        return ls;
    }

    // The camera as its actors have moved it; unchanged when that would leave it degenerate.
    Camera cameraAt(const ScenePose& pose) const {
        const glm::dvec3 eye0(toGlm(*cam_.position())), look0(toGlm(*cam_.viewpoint())),
            up(toGlm(*cam_.viewup()));
        glm::dvec3 eye = eye0, look = look0;
        if (const ActorPose* a = pose.of(cam_.position_actor()))
            eye = glm::dvec3(a->toWorld(glm::vec3(eye0)));
        if (const ActorPose* a = pose.of(cam_.viewpoint_actor()))
            look = glm::dvec3(a->toWorld(glm::vec3(look0)));
        glm::dvec3 dir = look - eye;
        if (glm::length(dir) <= 0 ||
            glm::length(glm::cross(glm::normalize(dir), glm::normalize(up))) <
                tolerance::kParallelSine)
            return camera_;
        return Camera(eye, look, up, cam_.fov_x(), cam_.fov_y(), job_.width(), job_.height());
    }

    // Runs body(row, counts) for every row of the render box, in parallel, and reports
    // progress.
    template <class Body> void forRows(Body&& body) {
        arena_.execute([&] {
            tbb::parallel_for(tbb::blocked_range<uint32_t>(top_, bottom_ + 1, 1),
                              [&](const auto& range) {
                                  RayCounts& local = counts_.local();
                                  for (uint32_t row = range.begin(); row != range.end(); ++row) {
                                      body(row, local);
                                      rowFinished();
                                  }
                              });
        });
    }

    void rowFinished() {
        uint32_t done = ++rowsDone_;
        if (options_.progress &&
            (done == progressRows_ || done % std::max(1u, progressRows_ / 200) == 0))
            options_.progress(double(done) / progressRows_);
    }

    // A primary sample: one ray at the render's time, or the average over the shutter's time
    // samples, each with everything (the camera too) where its actors have it then.
    template <class MakeRay>
    glm::dvec3 sample(uint32_t x, uint32_t row, uint32_t s, RayCounts& local, MakeRay&& makeRay) {
        if (!blur_)
            return glm::dvec3(
                shader_.primary(makeRay(staticCamera_), {x, row, s}, local, &staticPose_));
        ScenePose& scratch = scratchPoses_.local();
        glm::dvec3 sum(0.0);
        for (uint32_t k = 0; k < timeSamples_; ++k) {
            double slot =
                jitter_ ? (k + random01(options_.seed, x, row, s * 64 + k, 0, SampleUse::Time)) /
                              timeSamples_
                        : double(k) / (timeSamples_ - 1);
            shader_.poseAt(timeFrom_ + slot * (timeTo_ - timeFrom_), scratch);
            Camera moved = cameraAt(scratch);
            sum += glm::dvec3(
                shader_.primary(makeRay(moved), {x, row, s * timeSamples_ + k}, local, &scratch));
        }
        return sum / double(timeSamples_);
    }

    // One ray through each pixel's integer coordinate.
    void firstPass(Image& image) {
        forRows([&](uint32_t row, RayCounts& local) {
            double cy = double(job_.height()) - 1.0 - row;
            for (uint32_t x = left_; x <= right_; ++x) {
                glm::dvec3 colour = sample(x, row, 0, local,
                                           [&](const Camera& camera) { return camera.ray(x, cy); });
                toBytes(Color(colour), image.pixel(x, row));
            }
        });
    }

    // Which pixels get n×n sub-rays (docs/sampling.md, "Adaptive supersampling (ANTIALIAS)"): every
    // one with depth of field or for a reference; else the box's first and last rows and columns,
    // and every pixel whose cross has high contrast together with its four neighbours. The test
    // reads the first pass only, so the choice does not depend on the order of work.
    std::vector<uint8_t> supersampledPixels(const Image& image) const {
        std::vector<uint8_t> marked(size_t{job_.width()} * job_.height(), 0);
        if (n_ <= 1) return marked;
        auto mark = [&](uint32_t x, uint32_t y) {
            if (x >= left_ && x <= right_ && y >= top_ && y <= bottom_)
                marked[size_t{y} * job_.width() + x] = 1;
        };
        const glm::vec3 threshold = toGlm(*job_.antialias()->contrast());
        for (uint32_t y = top_; y <= bottom_; ++y)
            for (uint32_t x = left_; x <= right_; ++x) {
                bool edge = y == top_ || y == bottom_ || x == left_ || x == right_;
                if (everyPixel_ || edge) {
                    mark(x, y);
                } else if (highContrast(image, x, y, threshold)) {
                    mark(x, y), mark(x - 1, y), mark(x + 1, y), mark(x, y - 1), mark(x, y + 1);
                }
            }
        return marked;
    }

    // Sub-rays at the centres of an n×n grid of width W around each marked pixel, weighted by
    // a gaussian (σ = 1 pixel) normalised to 1. The original placed them at the cells' corners
    // while weighting them as if centred; we centre them (docs/compatibility.md).
    void supersample(Image& image, const std::vector<uint8_t>& marked) {
        const uint32_t n = n_;
        const double width = job_.antialias()->filter_width();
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
            double cy = double(job_.height()) - 1.0 - row;
            for (uint32_t x = left_; x <= right_; ++x) {
                if (!marked[size_t{row} * job_.width() + x]) continue;
                // Without RANDJIT the seed changes nothing, the lens pairing included.
                const uint64_t lensKey = pixelKey(jitter_ ? options_.seed : 0, x, row);
                glm::dvec3 sum(0.0);
                for (uint32_t j = 0; j < n; ++j)
                    for (uint32_t i = 0; i < n; ++i) {
                        uint32_t s = j * n + i;
                        double px = x + offsets[i], py = cy + offsets[j];
                        auto makeRay = [&](const Camera& c) {
                            if (!lens_) return c.ray(px, py);
                            glm::dvec2 l = lensPoint(i, j, n, lensKey, jitter_);
                            return c.lensRay(px, py, l.x, l.y, aperture_, cam_.focal_distance());
                        };
                        sum += weights[s] * sample(x, row, s, local, makeRay);
                    }
                toBytes(Color(sum), image.pixel(x, row));
            }
        });
    }

    const RenderOptions& options_;
    const fb::Job& job_;
    const fb::Camera& cam_;
    const Camera camera_;
    const double timeFrom_, timeTo_;
    const bool reference_;
    const uint32_t n_; // sub-rays per axis
    Shader shader_;
    const uint32_t top_, bottom_, left_, right_;
    tbb::task_arena arena_;
    uint32_t timeSamples_ = 1;
    bool blur_ = false;
    ScenePose staticPose_;
    Camera staticCamera_ = camera_;
    double aperture_ = 0.0;
    bool lens_ = false, jitter_ = false, everyPixel_ = false;
    uint32_t progressRows_ = 1;
    std::atomic<uint32_t> rowsDone_{0};
    tbb::enumerable_thread_specific<RayCounts> counts_;
    tbb::enumerable_thread_specific<ScenePose> scratchPoses_;
};

} // namespace

Image renderJob(const fb::SceneFile& file, uint32_t jobIndex, const RenderOptions& options,
                RenderStats* stats) {
    JobRender render(file, jobIndex, options);
    return render.render(stats);
}

} // namespace rs::render
