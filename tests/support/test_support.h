// Helpers the tests share: compile script text in memory, render a job, find the shared
// reference material.
#pragma once

#include "image/image.h"
#include "sceneio/scene_file.h"

#include <optional>
#include <string>

namespace rs::test {

// The shared reference directory, or empty when it is absent (tests then RS_SKIP_MISSING).
std::string sharedDir();

// Compiles plain command text; on error returns nothing and puts the diagnostics in `errors`.
std::optional<sceneio::SceneFile> compile(const std::string& script, std::string* errors = nullptr,
                                          const std::string& name = "test.ray");

// The formatted diagnostics (errors, warnings and notes) compiling `script` produces.
std::string diagnostics(const std::string& script, const std::string& name = "test.ray");

Image render(const sceneio::SceneFile& file, uint32_t job = 0, unsigned threads = 0);

// Compiles and renders job 0; fails the current test when the script does not compile.
Image renderScript(const std::string& script);

// A pixel as [r, g, b] for messages.
std::string pixelText(const Image& image, uint32_t x, uint32_t y);

} // namespace rs::test
