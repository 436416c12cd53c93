// Runs a REXX program with rsc's interpreter and writes what happened in the oracle's line
// format (see oracle_host.cpp), so the two can be compared line by line.
#pragma once

#include "base/diagnostics.h"
#include "rexx/rexx.h"

#include <memory>
#include <string>
#include <vector>

namespace rs::rexx::test {

struct Run {
    std::unique_ptr<SourceFile> file; // the diagnostics point into it
    std::vector<std::string> events;  // SAY, CMD, SKIP lines, then "END n"
    DiagnosticEngine diags;
    bool ok = false;
};

// `path` names the program in diagnostics; `text` is the program.
Run runOurs(const std::string& path, const std::string& text, const Options& options = {});

// The REXX error number in a diagnostic message "REXX error N: ...", or 0.
int rexxErrorNumber(const std::string& message);

} // namespace rs::rexx::test
