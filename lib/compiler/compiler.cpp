#include "compiler/compiler.h"

#include "base/error_codes.h"
#include "rexx/rexx.h"
#include "scene/builder.h"
#include "sceneio/scene_file.h"
#include "script/plain.h"

#include <filesystem>

namespace rs {

Dialect chooseDialect(std::string_view text, Dialect requested) {
    if (requested != Dialect::Auto) return requested;
    return rexx::looksLikeRexx(text) ? Dialect::Rexx : Dialect::Plain;
}

bool runScript(const SourceFile& file, CommandHost& host, DiagnosticEngine& diags,
               SourceManager& sources, const CompileOptions& options,
               std::vector<std::string>* filesRead) {
    if (chooseDialect(file.text(), options.dialect) == Dialect::Rexx)
        return rexx::run(file, host, diags);
    return runPlain(file, host, diags, sources, filesRead);
}

namespace {

std::optional<scene::Program> compileScript(const SourceFile& file, SourceManager& sources,
                                            DiagnosticEngine& diags,
                                            const CompileOptions& options) {
    scene::BuilderOptions builderOptions;
    std::filesystem::path dir = std::filesystem::path(file.path()).parent_path();
    builderOptions.scriptDirectory = dir.empty() ? "." : dir.string();
    scene::SceneBuilder builder(diags, builderOptions);
    size_t errors = diags.errorCount();
    std::vector<std::string> included;
    bool ok = runScript(file, builder, diags, sources, options, &included);
    scene::Program program = builder.finish();
    if (!ok || diags.errorCount() != errors) return std::nullopt;
    program.source = file.path();
    program.dependencies.insert(program.dependencies.begin(), included.begin(), included.end());
    return program;
}

} // namespace

std::optional<scene::Program> compileFile(SourceManager& sources, const std::string& path,
                                          DiagnosticEngine& diags, const CompileOptions& options) {
    auto file = sources.load(path);
    if (!file) {
        diags.error({}, file.error().message, err::kFileOpen);
        return std::nullopt;
    }
    return compileScript(**file, sources, diags, options);
}

std::optional<scene::Program> compileText(SourceManager& sources, const std::string& name,
                                          std::string text, DiagnosticEngine& diags,
                                          const CompileOptions& options) {
    return compileScript(*sources.add(name, std::move(text)), sources, diags, options);
}

std::string makeDependencies(const std::string& target, const std::string& script,
                             const std::vector<std::string>& dependencies) {
    auto word = [](const std::string& s) {
        std::string out;
        for (char c : s) {
            if (c == ' ' || c == '#' || c == '\\') out += '\\';
            if (c == '$') out += '$';
            out += c;
        }
        return out;
    };
    std::string rule = word(target) + ":";
    rule += " " + word(script);
    for (const std::string& d : dependencies) rule += " \\\n  " + word(d);
    rule += "\n";
    for (const std::string& d : dependencies) rule += "\n" + word(d) + ":\n";
    return rule;
}

std::vector<uint8_t> serialize(const scene::Program& program) {
    return serialize(lower::lower(program));
}

std::vector<uint8_t> serialize(const lower::Program& lowered) {
    return sceneio::writeSceneFile(lowered, std::string("rsc ") + RS_VERSION_STRING);
}

} // namespace rs
