#include "script/plain.h"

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

bool runPlain(const SourceFile& file, CommandHost& host, DiagnosticEngine& diags,
              const PlainOptions& options) {
    size_t errorsBefore = diags.errorCount();
    for (uint32_t line = 1; line <= file.lineCount(); ++line) {
        std::string_view text = commandText(file.line(line));
        if (text.find_first_not_of(" \t") == std::string_view::npos) continue;
        Command command{std::string(text), SourceLocation{&file, line, 1, 1}, true};
        Reply reply = host.send(command);
        if (reply.rc == 0 && reply.stop) { // QUIT
            for (uint32_t rest = line + 1; rest <= file.lineCount(); ++rest) {
                std::string_view after = commandText(file.line(rest));
                size_t first = after.find_first_not_of(" \t");
                if (first == std::string_view::npos) continue;
                diags.warning(SourceLocation{&file, rest, static_cast<uint32_t>(first) + 1,
                                             static_cast<uint32_t>(after.size() - first)},
                              "commands after QUIT are not executed");
                break;
            }
            break;
        }
        if (diags.errorCount() - errorsBefore >= options.maxErrors) {
            diags.note(SourceLocation{&file, line, 0, 0},
                       "stopping after " + std::to_string(options.maxErrors) + " errors");
            break;
        }
    }
    return diags.errorCount() == errorsBefore;
}

} // namespace rs
