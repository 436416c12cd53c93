// rexx: the REXX interpreter that runs Amiga-style `.ray` scene scripts inside rsc. It owns
// the REXX language (ANSI X3.274 with ARexx's additions); the strings a script addresses to
// RAYSTORM go to a CommandHost, everything else stays sandboxed (see docs/rexx.md).
#pragma once

#include "base/diagnostics.h"
#include "base/source.h"
#include "script/command.h"

#include <cstdint>
#include <string_view>

namespace rs::rexx {

struct Options {
    // Clauses executed before the program is stopped as a runaway loop: scene scripts run
    // to a few million clauses, and an endless loop stops within a second or two.
    uint64_t maxClauses = 10'000'000;
    // Nested CALLs, function calls and INTERPRETs before the program is stopped as a
    // runaway recursion.
    unsigned maxCallDepth = 400;
    // The seed RANDOM starts from unless the script passes one; the generator is ours, so a
    // script makes the same numbers on every machine.
    uint64_t randomSeed = 1996;
};

// Runs a REXX program. Commands addressed to RAYSTORM, RAYSTORM.1, RAYSTORM.n (any case) go
// to `host`, located at the clause that sent them; commands for any other environment are
// skipped with a warning. SAY reports its text as a note at the SAY clause. Every error is
// reported to `diags` as "REXX error N: text" at the place it happened, syntax errors before
// anything runs. Returns false if the program stopped with an error or the host asked to stop
// (Reply::stop); true when it ended normally (EXIT, RETURN, or the end of the program).
bool run(const SourceFile& program, CommandHost& host, DiagnosticEngine& diags,
         const Options& options = {});

// True when a script is REXX by the REXX rule: its first non-blank characters are "/*".
bool looksLikeRexx(std::string_view text);

} // namespace rs::rexx
