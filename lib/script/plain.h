// script: the plain command form of a scene script: one RayStorm command per line, `//`
// comments to the end of a line, blank lines ignored (the PC version's language, with
// Amiga ReadArgs argument rules). INCLUDE and INCLUDEPATH belong to this front end: an
// included file's commands are sent as if they stood in place of the INCLUDE line.
#pragma once

#include "base/diagnostics.h"
#include "base/source.h"
#include "script/command.h"

#include <string>
#include <vector>

namespace rs {

struct PlainOptions {
    // Stop after this many errors; each line is independent, so later lines still get checked.
    size_t maxErrors = 20;
    // INCLUDE files nest at most this deep (the PC version's limit).
    size_t maxIncludeDepth = 10;
};

// Sends every command of `file` (and of the files it includes, read through `sources`) to
// `host`. Included files are appended to `filesRead` when given. Returns false if any command
// failed.
bool runPlain(const SourceFile& file, CommandHost& host, DiagnosticEngine& diags,
              SourceManager& sources, std::vector<std::string>* filesRead = nullptr,
              const PlainOptions& options = {});

// The command text of one line: the line without its `//` comment (a `//` inside a quoted
// item does not start a comment), or empty for a blank or comment line.
std::string_view commandText(std::string_view line);

} // namespace rs
