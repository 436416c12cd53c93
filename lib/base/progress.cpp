#include "base/progress.h"

#include <cmath>
#include <cstdio>
#include <unistd.h>

namespace rs {

ProgressLine::ProgressLine(std::string label, bool enabled)
    : label_(std::move(label)), active_(enabled && isatty(STDERR_FILENO)),
      start_(std::chrono::steady_clock::now()), lastDraw_(start_) {}

ProgressLine::~ProgressLine() {
    finish();
}

std::string formatDuration(double seconds) {
    if (!std::isfinite(seconds) || seconds < 0) return "?";
    long tenths = std::lround(seconds * 10);
    long minutes = tenths / 600;
    double rest = (tenths % 600) / 10.0;
    char buf[64];
    if (minutes >= 60)
        std::snprintf(buf, sizeof buf, "%ld:%02ld:%04.1f", minutes / 60, minutes % 60, rest);
    else
        std::snprintf(buf, sizeof buf, "%ld:%04.1f", minutes, rest);
    return buf;
}

void ProgressLine::update(double fraction) {
    if (!active_) return;
    std::lock_guard lock(mutex_);
    auto now = std::chrono::steady_clock::now();
    if (drawn_ && fraction < 1.0 && now - lastDraw_ < std::chrono::milliseconds(100)) return;
    lastDraw_ = now;
    double elapsed = std::chrono::duration<double>(now - start_).count();
    double remaining = fraction > 0 ? elapsed * (1.0 - fraction) / fraction : NAN;
    std::fprintf(stderr, "\r%s %3d%%  elapsed %s  remaining %s\x1b[K", label_.c_str(),
                 static_cast<int>(fraction * 100), formatDuration(elapsed).c_str(),
                 formatDuration(remaining).c_str());
    std::fflush(stderr);
    drawn_ = true;
}

void ProgressLine::finish() {
    if (!active_) return;
    std::lock_guard lock(mutex_);
    if (drawn_) std::fprintf(stderr, "\r\x1b[K");
    std::fflush(stderr);
    drawn_ = false;
}

} // namespace rs
