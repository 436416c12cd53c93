// base: whole-file reads and atomic writes. Every output of the toolchain is written to a
// temporary file beside its target and renamed, so a failed run leaves no partial file.
#pragma once

#include "base/expected.h"

#include <string>
#include <string_view>

namespace rs {

Expected<std::string> readFile(const std::string& path);

// Writes `data` to `path` atomically.
Expected<void> writeFileAtomically(const std::string& path, std::string_view data);

// A temporary path beside `target` that becomes `target` on commit(); if commit() is never
// called, the destructor removes the temporary file. For writers that want a path of their
// own (OpenImageIO).
class AtomicOutput {
  public:
    explicit AtomicOutput(std::string target);
    ~AtomicOutput();
    AtomicOutput(const AtomicOutput&) = delete;
    AtomicOutput& operator=(const AtomicOutput&) = delete;

    const std::string& tempPath() const { return temp_; }
    const std::string& target() const { return target_; }
    Expected<void> commit();

  private:
    std::string target_;
    std::string temp_;
    bool committed_ = false;
};

} // namespace rs
