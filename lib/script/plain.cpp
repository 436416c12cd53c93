#include "script/plain.h"

#include "base/error_codes.h"
#include "script/readargs.h"

#include <algorithm>
#include <filesystem>
#include <variant>

namespace rs {

std::string_view commandText(std::string_view line) {
    bool quoted = false;
    for (size_t i = 0; i < line.size(); ++i) {
        char c = line[i];
        if (c == '"') quoted = !quoted;
        bool boundary = i == 0 || line[i - 1] == ' ' || line[i - 1] == '\t';
        if (!quoted && c == '/' && i + 1 < line.size() && line[i + 1] == '/' && boundary) {
            line = line.substr(0, i);
            break;
        }
    }
    size_t end = line.find_last_not_of(" \t\r");
    if (end == std::string_view::npos) return {};
    return line.substr(0, end + 1);
}

namespace {

bool isWord(std::string_view text, std::string_view word) {
    if (text.size() != word.size()) return false;
    for (size_t i = 0; i < word.size(); ++i)
        if (std::toupper(static_cast<unsigned char>(text[i])) != word[i]) return false;
    return true;
}

class PlainRunner {
  public:
    PlainRunner(CommandHost& host, DiagnosticEngine& diags, SourceManager& sources,
                std::vector<std::string>* filesRead, const PlainOptions& options)
        : host_(host), diags_(diags), sources_(sources), filesRead_(filesRead), options_(options),
          errorsBefore_(diags.errorCount()) {}

    // False once the script must stop (QUIT, too many errors).
    bool run(const SourceFile& file) {
        stack_.push_back(&file);
        bool go = true;
        for (uint32_t line = 1; go && line <= file.lineCount(); ++line) go = runLine(file, line);
        stack_.pop_back();
        return go;
    }

    bool succeeded() const { return diags_.errorCount() == errorsBefore_; }

  private:
    bool runLine(const SourceFile& file, uint32_t line) {
        std::string_view text = commandText(file.line(line));
        if (text.find_first_not_of(" \t") == std::string_view::npos) return true;
        Command command{std::string(text), SourceLocation{&file, line, 1, 1}, true};
        auto split = splitItems(command.text);
        if (auto* items = std::get_if<std::vector<ArgItem>>(&split); items && !items->empty()) {
            if (isWord(items->front().text, "INCLUDE")) return include(command, *items);
            if (isWord(items->front().text, "INCLUDEPATH")) return includePath(command, *items);
        }
        Reply reply = host_.send(command);
        if (reply.rc == 0 && reply.stop) {
            warnAfterQuit(file, line);
            return false;
        }
        return belowErrorLimit(command.where);
    }

    void error(const Command& c, const ArgItem& at, std::string message, int code) {
        diags_.error(c.where.shifted(at.offset, std::max<uint32_t>(at.length, 1)),
                     std::move(message), code);
    }

    bool belowErrorLimit(const SourceLocation& where) {
        if (diags_.errorCount() - errorsBefore_ < options_.maxErrors) return true;
        diags_.note(SourceLocation{where.file, where.line, 0, 0},
                    "stopping after " + std::to_string(options_.maxErrors) + " errors");
        return false;
    }

    bool includePath(const Command& c, const std::vector<ArgItem>& items) {
        if (items.size() != 2) {
            error(c, items.front(),
                  "INCLUDEPATH takes one argument: a ;-separated list of directories",
                  err::kSyntax);
            return belowErrorLimit(c.where);
        }
        path_.clear();
        const std::string& list = items[1].text;
        for (size_t start = 0; start <= list.size();) {
            size_t semi = std::min(list.find(';', start), list.size());
            if (semi > start) path_.push_back(list.substr(start, semi - start));
            start = semi + 1;
        }
        return true;
    }

    bool include(const Command& c, const std::vector<ArgItem>& items) {
        if (items.size() != 2) {
            error(c, items.front(), "INCLUDE takes one argument: the file to include",
                  err::kSyntax);
            return belowErrorLimit(c.where);
        }
        const ArgItem& name = items[1];
        if (stack_.size() > options_.maxIncludeDepth) {
            error(c, name,
                  "INCLUDE nested more than " + std::to_string(options_.maxIncludeDepth) + " deep",
                  err::kIncludeNesting);
            return false;
        }
        // As given, beside the including file, then on INCLUDEPATH.
        namespace fs = std::filesystem;
        std::vector<std::string> candidates{name.text};
        fs::path here = fs::path(c.where.file->path()).parent_path();
        if (!fs::path(name.text).is_absolute()) {
            if (!here.empty()) candidates.push_back((here / name.text).string());
            // INCLUDEPATH entries as given, then relative to the including file.
            for (const std::string& dir : path_) {
                candidates.push_back((fs::path(dir) / name.text).string());
                if (!here.empty() && fs::path(dir).is_relative())
                    candidates.push_back((here / dir / name.text).string());
            }
        }
        std::string found;
        for (const std::string& candidate : candidates) {
            std::error_code ec;
            if (fs::is_regular_file(candidate, ec)) {
                found = candidate;
                break;
            }
        }
        if (found.empty()) {
            std::string tried;
            for (const std::string& p : candidates) tried += (tried.empty() ? "" : ", ") + p;
            error(c, name,
                  "cannot open include file " + quote(name.text) + " (looked for " + tried + ")",
                  err::kFileOpen);
            return belowErrorLimit(c.where);
        }
        std::error_code ec;
        fs::path canonical = fs::weakly_canonical(found, ec);
        for (const SourceFile* open : stack_) {
            if (fs::weakly_canonical(open->path(), ec) == canonical) {
                error(c, name,
                      "INCLUDE of " + quote(name.text) + " includes itself (through " +
                          quote(stack_.back()->path()) + ")",
                      err::kIncludeNesting);
                return false;
            }
        }
        auto file = sources_.load(found);
        if (!file) {
            error(c, name, file.error().message, err::kFileOpen);
            return belowErrorLimit(c.where);
        }
        if (filesRead_ &&
            std::find(filesRead_->begin(), filesRead_->end(), found) == filesRead_->end())
            filesRead_->push_back(found);
        return run(**file);
    }

    void warnAfterQuit(const SourceFile& file, uint32_t line) {
        for (uint32_t rest = line + 1; rest <= file.lineCount(); ++rest) {
            std::string_view after = commandText(file.line(rest));
            size_t first = after.find_first_not_of(" \t");
            if (first == std::string_view::npos) continue;
            diags_.warning(SourceLocation{&file, rest, static_cast<uint32_t>(first) + 1,
                                          static_cast<uint32_t>(after.size() - first)},
                           "commands after QUIT are not executed");
            return;
        }
    }

    CommandHost& host_;
    DiagnosticEngine& diags_;
    SourceManager& sources_;
    std::vector<std::string>* filesRead_;
    const PlainOptions& options_;
    size_t errorsBefore_;
    std::vector<const SourceFile*> stack_;
    std::vector<std::string> path_;
};

} // namespace

bool runPlain(const SourceFile& file, CommandHost& host, DiagnosticEngine& diags,
              SourceManager& sources, std::vector<std::string>* filesRead,
              const PlainOptions& options) {
    PlainRunner runner(host, diags, sources, filesRead, options);
    runner.run(file);
    return runner.succeeded();
}

} // namespace rs
