// base: the progress line long work shows on a terminal: percent, elapsed and remaining time,
// redrawn in place on stderr. Silent when stderr is not a terminal or when disabled (--quiet).
#pragma once

#include <chrono>
#include <mutex>
#include <string>

namespace rs {

class ProgressLine {
  public:
    // `enabled` false (or stderr not a terminal) makes every call a no-op.
    ProgressLine(std::string label, bool enabled);
    ~ProgressLine();

    // Thread-safe; redraws at most ten times a second.
    void update(double fraction);
    // Clears the line.
    void finish();

    bool active() const { return active_; }

  private:
    std::string label_;
    bool active_;
    bool drawn_ = false;
    std::mutex mutex_;
    std::chrono::steady_clock::time_point start_, lastDraw_;
};

// "1:02.5" style durations for progress and statistics.
std::string formatDuration(double seconds);

} // namespace rs
