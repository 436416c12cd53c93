// render: what rsrun does with a scene file's jobs: list them, and render a job to the files its
// SAVEPICs named or to a file the user chose.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <string>

#include "base/expected.h"
#include "image/image.h"
#include "render/renderer.h"

namespace rs::render {

ImageFormat toImageFormat(fb::PictureFormat format);

// One line per job: index, size, render box if not the whole picture, time interval, QUICK,
// outputs.
void listJobs(const fb::SceneFile& file, std::ostream& out);

// Renders `job` and writes it to each of its SAVEPIC outputs, relative to `directory`.
Expected<void> renderToOutputs(const fb::SceneFile& file, uint32_t job, const std::string& directory,
                               const RenderOptions& options, RenderStats* stats);

// Renders `job` to `path`, in the format its extension names.
Expected<void> renderToFile(const fb::SceneFile& file, uint32_t job, const std::string& path,
                            const RenderOptions& options, RenderStats* stats);

// Rays by kind, time and rays per second, for --stats.
void printStats(const RenderStats& stats, std::ostream& out);

} // namespace rs::render
