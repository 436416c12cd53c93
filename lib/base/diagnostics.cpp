#include "base/diagnostics.h"

#include <ostream>

namespace rs {

void DiagnosticEngine::report(Diagnostic d) {
    if (d.severity == Severity::Error) ++errors_;
    if (d.severity == Severity::Warning) ++warnings_;
    bool show = !(quiet_ && d.severity != Severity::Error);
    if (out_ && show) *out_ << format(d) << std::flush;
    all_.push_back(std::move(d));
}

std::string DiagnosticEngine::format(const Diagnostic& d) {
    std::string s;
    if (d.where.file) {
        s += d.where.file->path();
        if (d.where.line > 0) {
            s += ':' + std::to_string(d.where.line);
            if (d.where.column > 0) s += ':' + std::to_string(d.where.column);
        }
        s += ": ";
    }
    switch (d.severity) {
    case Severity::Error:
        s += "error";
        break;
    case Severity::Warning:
        s += "warning";
        break;
    case Severity::Note:
        s += "note";
        break;
    }
    if (d.code != 0) s += '[' + std::to_string(d.code) + ']';
    s += ": ";
    s += d.message;
    s += '\n';
    if (d.where.valid() && d.where.column > 0) {
        std::string_view line = d.where.file->line(d.where.line);
        s += line;
        s += '\n';
        // Copy tabs from the source line so the caret lines up however tabs are shown.
        size_t col = d.where.column - 1;
        for (size_t i = 0; i < col; ++i) s += (i < line.size() && line[i] == '\t') ? '\t' : ' ';
        s += '^';
        size_t len = d.where.length;
        if (col < line.size() && len > line.size() - col) len = line.size() - col;
        for (size_t i = 1; i < len; ++i) s += '~';
        s += '\n';
    }
    return s;
}

std::string quote(std::string_view text) {
    constexpr size_t kMax = 60;
    std::string s = "'";
    if (text.size() > kMax) {
        s += text.substr(0, kMax);
        s += "...";
    } else {
        s += text;
    }
    s += '\'';
    return s;
}

} // namespace rs
