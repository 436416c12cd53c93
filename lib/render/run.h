// render: rsrun as a library: the options its command line sets and what it does with them
// (list the jobs, write make rules or stamps, render jobs, frames or a time interval to their
// SAVEPIC names or a file, compare, print statistics). rsrun's main fills RunOptions with CLI11
// and calls run().
#pragma once

#include <cstdint>
#include <iosfwd>
#include <optional>
#include <string>

namespace rs::render {

struct RunOptions {
    std::string scene;           // the .rsb file
    std::string directory = "."; // -C: SAVEPIC names are relative to it
    std::string output;          // -o: one file (or a frame pattern with --frames)
    std::optional<uint32_t> job; // --job
    unsigned threads = 0;        // 0: every core
    bool list = false, quiet = false, stats = false, makefile = false;
    uint64_t seed = 0;
    uint32_t antialias = 0, softShadow = 0, reference = 0; // 0: the job's own
    std::optional<bool> adaptiveSoftShadow;                // --softshadow-mode
    std::string compare, sampleMap, stamps;
    std::string time;   // --time T or FROM:TO, as typed
    std::string frames; // --frames A-B, as typed
    // The command the --makefile rules run (rsrun's own path, or "rsrun").
    std::string self = "rsrun";
};

// What rsrun exits with: 0 done, 1 a job or file failed, 2 the options do not fit the file.
// Pictures and files go where the options say; listings to `out`, messages to `err`.
int run(const RunOptions& options, std::ostream& out, std::ostream& err);

} // namespace rs::render
