// The built-in function table, put together from the families in builtins_*.cpp, and the
// functions a sandboxed scene compiler refuses.
#include "rexx/builtins.h"

namespace rs::rexx {

namespace builtin {

std::vector<Word> wordsOf(std::string_view s) {
    std::vector<Word> w;
    size_t i = 0;
    while (i < s.size()) {
        while (i < s.size() && isWhite(s[i])) ++i;
        size_t j = i;
        while (j < s.size() && !isWhite(s[j])) ++j;
        if (j > i) w.push_back({i, j - i});
        i = j;
    }
    return w;
}

int hexDigit(char c) {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
}

std::optional<std::string> radixDigits(std::string_view s, bool binary) {
    if (!s.empty() && (isWhite(s.front()) || isWhite(s.back()))) return std::nullopt;
    size_t group = binary ? 4 : 2;
    std::string digits;
    size_t len = 0;
    bool first = true;
    for (size_t i = 0; i <= s.size(); ++i) {
        char c = i < s.size() ? s[i] : ' ';
        if (isWhite(c)) {
            if (i < s.size() && i > 0 && isWhite(s[i - 1])) continue;
            if (!first && len % group != 0) return std::nullopt;
            first = false;
            len = 0;
            continue;
        }
        if (binary ? (c != '0' && c != '1') : hexDigit(c) < 0) return std::nullopt;
        digits.push_back(c);
        ++len;
    }
    return digits;
}

} // namespace builtin

namespace {

const builtin::Table& table() {
    static const builtin::Table kTable = [] {
        builtin::Table t;
        builtin::addStringFunctions(t);
        builtin::addWordFunctions(t);
        builtin::addConversionFunctions(t);
        builtin::addNumberFunctions(t);
        builtin::addMathFunctions(t);
        builtin::addEnvironmentFunctions(t);
        return t;
    }();
    return kTable;
}

// Functions a sandboxed compiler refuses: ARexx's and ANSI's file, clock, library and
// system interfaces.
bool isSandboxed(const std::string& name) {
    static const char* const kNames[] = {
        "OPEN",       "CLOSE",       "READCH",          "READLN",   "WRITECH",  "WRITELN",
        "EOF",        "SEEK",        "EXISTS",          "DELETE",   "RENAME",   "MAKEDIR",
        "LINEIN",     "LINEOUT",     "CHARIN",          "CHAROUT",  "LINES",    "CHARS",
        "STREAM",     "ADDLIB",      "REMLIB",          "SHOWDIR",  "SHOWLIST", "STATEF",
        "GETCLIP",    "SETCLIP",     "IMPORT",          "EXPORT",   "STORAGE",  "GETSPACE",
        "FREESPACE",  "PRAGMA",      "DELAY",           "DATE",     "TIME",     "RXFUNCADD",
        "RXFUNCDROP", "RXFUNCQUERY", "ADDRESS_COMMAND", "GETENV",   "SETENV",   "DIRECTORY",
        "FORBID",     "PERMIT",      "CLOSEPORT",       "OPENPORT", "GETPKT",   "GETARG",
        "REPLY",      "WAITPKT",     "TYPEPKT",         "NULL",     "OFFSET",   "EXTERNALS",
        "USERID"};
    for (const char* n : kNames)
        if (name == n) return true;
    return false;
}

[[noreturn]] void sandboxed(const builtin::Call& c) {
    fail(48,
         c.name + " is not available in rsc: a scene compiler does not read or write files, "
                  "run programs, load libraries, wait, or look at the clock",
         c.where);
}

} // namespace

std::optional<std::string> callBuiltin(Interpreter& in, const std::string& name, const Args& args,
                                       const SourceLocation& where) {
    builtin::Call call{in, name, args, where};
    const auto& t = table();
    auto it = t.find(name);
    if (it != t.end()) return it->second(call);
    if (isSandboxed(name)) sandboxed(call);
    return std::nullopt;
}

} // namespace rs::rexx
