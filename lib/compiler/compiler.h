// compiler: the whole of rsc as a library: script text → front end (REXX or plain commands)
// → command stream → scene builder → scene model → lowering (lib/lower: welded groups, built
// octrees, surface traits) → scene file bytes (lib/sceneio's writer, which only writes).
#pragma once

#include "base/diagnostics.h"
#include "base/source.h"
#include "lower/lower.h"
#include "scene/model.h"
#include "script/command.h"

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace rs {

enum class Dialect { Auto, Rexx, Plain };

struct CompileOptions {
    Dialect dialect = Dialect::Auto;
};

// Which front end reads `text`: REXX when its first non-blank characters are "/*" (the
// REXX rule), plain commands otherwise, unless the options say.
Dialect chooseDialect(std::string_view text, Dialect requested);

// Runs the script's front end, sending each command to `host`; files it includes are read
// through `sources` and listed in `filesRead`. False on any error.
bool runScript(const SourceFile& file, CommandHost& host, DiagnosticEngine& diags,
               SourceManager& sources, const CompileOptions& options,
               std::vector<std::string>* filesRead = nullptr);

// Compiles a script file into the scene model; nothing on error (diagnostics say why).
std::optional<scene::Program> compileFile(SourceManager& sources, const std::string& path,
                                          DiagnosticEngine& diags, const CompileOptions& options);

// Compiles script text held in memory (tests).
std::optional<scene::Program> compileText(SourceManager& sources, const std::string& name,
                                          std::string text, DiagnosticEngine& diags,
                                          const CompileOptions& options = {});

// A make rule `target: script dependencies...`, plus an empty rule for each dependency so make
// does not stop when one is deleted (like gcc -MD -MP).
std::string makeDependencies(const std::string& target, const std::string& script,
                             const std::vector<std::string>& dependencies);

// The scene file bytes for a compiled program: lowered, then written.
std::vector<uint8_t> serialize(const scene::Program& program);
// The scene file bytes for a program already lowered (lower::lower).
std::vector<uint8_t> serialize(const lower::Program& lowered);

} // namespace rs
