// bench: what the benchmark drivers share: running a tool in a child process with its peak
// memory, CPU and wall time, reading POV-Ray's own timings, naming the processor, reading
// whole-number options and printing numbers.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace rs::bench {

// Seconds on a monotonic clock.
double now();

struct ChildResult {
    bool ok = false;                      // exited with status 0
    std::map<std::string, double> values; // "key value" lines of its output
    double wall = 0.0;                    // seconds
    double cpu = 0.0;    // user + system seconds of the child and every process it waited for
    double peakMB = 0.0; // peak resident memory of the child itself
    std::string output;  // stdout and stderr
};

// Runs args[0] with the other arguments in `dir`, its stdout and stderr to `log`, through a
// shell and GNU time (whose time and memory `cpu` includes).
ChildResult run(const std::vector<std::string>& args, const std::string& dir,
                const std::string& log);

// The same without a shell or GNU time in between: args[0] (looked up on PATH when it has no
// slash) is the child, so `wall` and `cpu` are that tool's whole process. `peakMB` is NaN:
// Linux hands a spawned child the peak of the process it came from, so wait4 cannot tell it.
ChildResult runDirect(const std::vector<std::string>& args, const std::string& dir,
                      const std::string& log);

// The processor the figures come from: its name, family and model, core count, and whether it
// has AVX2 and AVX-512 (Embree and our kernels pick their widest at run time).
std::string machineDescription();

// `text` as a whole number from 1 to `most`, or nothing after printing
// "tool: --key takes a whole number from 1 to most, not 'text'".
std::optional<uint32_t> wholeNumber(std::string_view tool, std::string_view key,
                                    std::string_view text, uint32_t most);

// POV-Ray's own "Parse Time", "Trace Time" etc. in seconds, from its statistics; NaN when
// the output has no such line.
double povTime(const std::string& output, const std::string& what);

// `v` with `digits` decimals, "-" for NaN.
std::string fmt(double v, int digits = 2);

} // namespace rs::bench
