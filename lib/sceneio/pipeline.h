// sceneio: what make needs to render a compiled animation: one target per picture, and stamp
// files that change only when the job behind them changes (rsrun --makefile, --stamps).
#pragma once

#include "base/expected.h"
#include "schema/scene_generated.h"

#include <iosfwd>
#include <span>
#include <string>

namespace rs::sceneio {

// Writes DIR/jobN for every job, holding the job's digest; a stamp whose digest is unchanged
// is left alone, so its time stays and make sees nothing new. DIR/all is always touched.
Expected<void> writeStamps(std::span<const uint8_t> bytes, const std::string& directory);

// A Makefile fragment: for every job with a SAVEPIC, a rule making its pictures (under
// `pictureDirectory`) from its stamp, and a variable listing every picture.
// `rsrun` is the command the rules run (overridable with make's RSRUN).
void writeMakefile(const fb::SceneFile& file, const std::string& scenePath,
                   const std::string& pictureDirectory, const std::string& rsrun,
                   std::ostream& out);

} // namespace rs::sceneio
