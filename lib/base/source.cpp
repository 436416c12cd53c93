#include "base/source.h"

#include "base/files.h"

#include <algorithm>

namespace rs {

SourceFile::SourceFile(std::string path, std::string text)
    : path_(std::move(path)), text_(std::move(text)) {
    lineStarts_.push_back(0);
    for (size_t i = 0; i < text_.size(); ++i) {
        if (text_[i] == '\n' && i + 1 < text_.size()) lineStarts_.push_back(i + 1);
    }
}

std::string_view SourceFile::line(uint32_t line) const {
    if (line == 0 || line > lineStarts_.size()) return {};
    size_t begin = lineStarts_[line - 1];
    size_t end = text_.find('\n', begin);
    if (end == std::string::npos) end = text_.size();
    if (end > begin && text_[end - 1] == '\r') --end;
    return std::string_view(text_).substr(begin, end - begin);
}

size_t SourceFile::lineOffset(uint32_t line) const {
    if (line == 0) return 0;
    if (line > lineStarts_.size()) return text_.size();
    return lineStarts_[line - 1];
}

std::pair<uint32_t, uint32_t> SourceFile::position(size_t offset) const {
    auto it = std::upper_bound(lineStarts_.begin(), lineStarts_.end(), offset);
    uint32_t line = static_cast<uint32_t>(it - lineStarts_.begin());
    return {line, static_cast<uint32_t>(offset - lineStarts_[line - 1] + 1)};
}

Expected<const SourceFile*> SourceManager::load(const std::string& path) {
    auto text = readFile(path);
    if (!text) return text.error();
    return add(path, std::move(*text));
}

const SourceFile* SourceManager::add(std::string path, std::string text) {
    files_.push_back(std::make_unique<SourceFile>(std::move(path), std::move(text)));
    return files_.back().get();
}

} // namespace rs
