#include "test_support.h"

#include "compiler/compiler.h"
#include "render/renderer.h"

#include <filesystem>
#include <gtest/gtest.h>
#include <sstream>

namespace rs::test {

std::string sharedDir() {
    std::error_code ec;
    if (std::filesystem::is_directory(RS_SHARED_DIR, ec)) return RS_SHARED_DIR;
    return {};
}

std::optional<sceneio::SceneFile> compile(const std::string& script, std::string* errors,
                                          const std::string& name) {
    std::ostringstream messages;
    DiagnosticEngine diags(&messages);
    SourceManager sources;
    auto program = compileText(sources, name, script, diags);
    if (errors) *errors = messages.str();
    if (!program) return std::nullopt;
    auto file = sceneio::SceneFile::fromBuffer(serialize(*program), name);
    if (!file) {
        if (errors) *errors += file.error().message;
        return std::nullopt;
    }
    return std::move(*file);
}

std::string diagnostics(const std::string& script, const std::string& name) {
    std::string errors;
    compile(script, &errors, name);
    return errors;
}

Image render(const sceneio::SceneFile& file, uint32_t job, unsigned threads) {
    render::RenderOptions options;
    options.threads = threads;
    return render::renderJob(file.root(), job, options);
}

Image renderScript(const std::string& script) {
    std::string errors;
    auto file = compile(script, &errors);
    if (!file) {
        ADD_FAILURE() << "script does not compile:\n" << errors;
        return {};
    }
    return render(*file);
}

std::string pixelText(const Image& image, uint32_t x, uint32_t y) {
    const uint8_t* p = image.pixel(x, y);
    return "[" + std::to_string(p[0]) + "," + std::to_string(p[1]) + "," + std::to_string(p[2]) +
           "]";
}

} // namespace rs::test
