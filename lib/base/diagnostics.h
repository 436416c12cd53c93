// base: compiler diagnostics. Every located message of rsc goes through a DiagnosticEngine,
// which formats it as `file:line:col: error[NNN]: message`, then the source line and a caret.
#pragma once

#include "base/source.h"

#include <cstddef>
#include <iosfwd>
#include <string>
#include <vector>

namespace rs {

enum class Severity { Note, Warning, Error };

struct Diagnostic {
    Severity severity = Severity::Error;
    int code = 0; // RayStorm's error number, 0 where none exists
    SourceLocation where;
    std::string message;
};

class DiagnosticEngine {
  public:
    // With `out`, each diagnostic is printed as soon as it is reported.
    explicit DiagnosticEngine(std::ostream* out = nullptr) : out_(out) {}

    void report(Diagnostic d);
    void error(const SourceLocation& where, std::string message, int code = 0) {
        report({Severity::Error, code, where, std::move(message)});
    }
    void warning(const SourceLocation& where, std::string message, int code = 0) {
        report({Severity::Warning, code, where, std::move(message)});
    }
    void note(const SourceLocation& where, std::string message) {
        report({Severity::Note, 0, where, std::move(message)});
    }

    size_t errorCount() const { return errors_; }
    size_t warningCount() const { return warnings_; }
    bool hasErrors() const { return errors_ > 0; }
    const std::vector<Diagnostic>& all() const { return all_; }
    // Warnings are not printed (they are still counted and kept).
    void setQuiet(bool quiet) { quiet_ = quiet; }

    // The whole text of a diagnostic, ending in a newline.
    static std::string format(const Diagnostic& d);

  private:
    std::ostream* out_;
    std::vector<Diagnostic> all_;
    size_t errors_ = 0;
    size_t warnings_ = 0;
    bool quiet_ = false;
};

// Quotes a piece of user text for a message: 'text', shortened if it is very long.
std::string quote(std::string_view text);

} // namespace rs
