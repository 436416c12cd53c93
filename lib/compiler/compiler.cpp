#include "compiler/compiler.h"

#include <filesystem>

#include "scene/builder.h"
#include "sceneio/scene_file.h"
#include "base/error_codes.h"
#include "script/plain.h"

namespace rs {

Dialect chooseDialect(std::string_view text, Dialect requested) {
    if (requested != Dialect::Auto) return requested;
    size_t first = text.find_first_not_of(" \t\r\n\f\v");
    if (first != std::string_view::npos && text.substr(first, 2) == "/*") return Dialect::Rexx;
    return Dialect::Plain;
}

bool runScript(const SourceFile& file, CommandHost& host, DiagnosticEngine& diags,
               const CompileOptions& options) {
    if (chooseDialect(file.text(), options.dialect) == Dialect::Rexx) {
        diags.error(SourceLocation{&file, 1, 1, 2},
                    "this script is REXX (it starts with /*); the REXX front end is not supported "
                    "yet (use --dialect plain for a plain command script that starts with a comment)");
        return false;
    }
    return runPlain(file, host, diags);
}

std::optional<scene::Program> compileScript(const SourceFile& file, DiagnosticEngine& diags,
                                            const CompileOptions& options) {
    scene::BuilderOptions builderOptions;
    std::filesystem::path dir = std::filesystem::path(file.path()).parent_path();
    builderOptions.scriptDirectory = dir.empty() ? "." : dir.string();
    scene::SceneBuilder builder(diags, builderOptions);
    size_t errors = diags.errorCount();
    bool ok = runScript(file, builder, diags, options);
    scene::Program program = builder.finish();
    if (!ok || diags.errorCount() != errors) return std::nullopt;
    program.source = file.path();
    return program;
}

std::optional<scene::Program> compileFile(SourceManager& sources, const std::string& path,
                                          DiagnosticEngine& diags, const CompileOptions& options) {
    auto file = sources.load(path);
    if (!file) {
        diags.error({}, file.error().message, err::kFileOpen);
        return std::nullopt;
    }
    return compileScript(**file, diags, options);
}

std::optional<scene::Program> compileText(SourceManager& sources, const std::string& name,
                                          std::string text, DiagnosticEngine& diags,
                                          const CompileOptions& options) {
    return compileScript(*sources.add(name, std::move(text)), diags, options);
}

std::vector<uint8_t> serialize(const scene::Program& program) {
    return sceneio::writeSceneFile(program, std::string("rsc ") + RS_VERSION_STRING);
}

} // namespace rs
