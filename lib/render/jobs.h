// render: what rsrun does with a scene file's jobs: list them, and render a job to the files its
// SAVEPICs named or to a file the user chose.
#pragma once

#include "base/expected.h"
#include "image/compare.h"
#include "image/image.h"
#include "render/renderer.h"

#include <cstdint>
#include <iosfwd>
#include <string>

namespace rs::render {

ImageFormat toImageFormat(fb::PictureFormat format);

// One line per job: index, size, render box if not the whole picture, time interval, QUICK,
// outputs.
void listJobs(const fb::SceneFile& file, std::ostream& out);

// Renders `job` and writes it to each of its SAVEPIC outputs, relative to `directory`. The
// picture is also left in `rendered` when given.
Expected<void> renderToOutputs(const fb::SceneFile& file, uint32_t job,
                               const std::string& directory, const RenderOptions& options,
                               RenderStats* stats, Image* rendered = nullptr);

// Renders `job` to `path`, in the format its extension names.
Expected<void> renderToFile(const fb::SceneFile& file, uint32_t job, const std::string& path,
                            const RenderOptions& options, RenderStats* stats,
                            Image* rendered = nullptr);

// Compares a render with a reference picture file: one line with RMSE, PSNR and the largest
// error (rsrun --compare).
Expected<std::string> compareWithFile(const Image& rendered, const std::string& referencePath);

// Writes which pixels were supersampled as a picture: white where they were (rsrun --sample-map).
Expected<void> writeSampleMap(const std::vector<uint8_t>& map, uint32_t width, uint32_t height,
                              const std::string& path);

// The file name of frame `frame` from a printf-style pattern with one integer conversion
// (`name%04d.png`); `%%` is a percent sign. Anything else is an error.
Expected<std::string> frameName(const std::string& pattern, long frame);

// Rays by kind, time and rays per second, for --stats.
void printStats(const RenderStats& stats, std::ostream& out);

} // namespace rs::render
