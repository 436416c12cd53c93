// base: script sources and positions in them. A SourceManager owns every file a compile
// reads, so a SourceLocation can quote its line long after the file was parsed.
#pragma once

#include "base/expected.h"

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace rs {

class SourceFile {
  public:
    SourceFile(std::string path, std::string text);

    const std::string& path() const { return path_; }
    const std::string& text() const { return text_; }

    // Number of lines (a final line without a newline counts).
    uint32_t lineCount() const { return static_cast<uint32_t>(lineStarts_.size()); }
    // Text of line `line` (1-based) without its line end.
    std::string_view line(uint32_t line) const;
    // Byte offset of the start of line `line` (1-based).
    size_t lineOffset(uint32_t line) const;
    // 1-based line and column of a byte offset.
    std::pair<uint32_t, uint32_t> position(size_t offset) const;

  private:
    std::string path_;
    std::string text_;
    std::vector<size_t> lineStarts_;
};

// A place in a source file: 1-based line and column, and the length of the text it points
// at (for the caret line). A default-constructed location means "no location".
struct SourceLocation {
    const SourceFile* file = nullptr;
    uint32_t line = 0;
    uint32_t column = 0;
    uint32_t length = 1;

    bool valid() const { return file != nullptr && line > 0; }
    // The same line, `delta` columns further right, pointing at `len` characters.
    SourceLocation shifted(uint32_t delta, uint32_t len) const {
        SourceLocation l = *this;
        l.column += delta;
        l.length = len;
        return l;
    }
};

class SourceManager {
  public:
    // Reads a file; its SourceFile lives as long as the manager.
    Expected<const SourceFile*> load(const std::string& path);
    // Adds text that did not come from a file (tests, INTERPRET).
    const SourceFile* add(std::string path, std::string text);
    // Every file loaded, in the order they were first read.
    const std::vector<std::unique_ptr<SourceFile>>& files() const { return files_; }

  private:
    std::vector<std::unique_ptr<SourceFile>> files_;
};

} // namespace rs
