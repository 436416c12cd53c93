// bench: what the benchmark drivers share: running a tool in a child process with its peak
// memory and wall time, reading POV-Ray's own timings, and printing numbers.
#pragma once

#include <map>
#include <string>
#include <vector>

namespace rs::bench {

// Seconds on a monotonic clock.
double now();

struct ChildResult {
    bool ok = false;                      // exited with status 0
    std::map<std::string, double> values; // "key value" lines of its output
    double wall = 0.0;                    // seconds
    double peakMB = 0.0;                  // peak resident memory of the child itself
    std::string output;                   // stdout and stderr
};

// Runs args[0] with the other arguments in `dir`, its stdout and stderr to `log`.
ChildResult run(const std::vector<std::string>& args, const std::string& dir,
                const std::string& log);

// POV-Ray's own "Parse Time", "Trace Time" etc. in seconds, from its statistics; NaN when
// the output has no such line.
double povTime(const std::string& output, const std::string& what);

// `v` with `digits` decimals, "-" for NaN.
std::string fmt(double v, int digits = 2);

} // namespace rs::bench
