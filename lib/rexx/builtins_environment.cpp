// The functions that look at the running program and its sandbox: its arguments, settings,
// variables, condition, queue and source, and the ports SHOW can see.
#include "rexx/builtins.h"
#include "rexx/lexer.h"

#include <algorithm>

namespace rs::rexx::builtin {

namespace {

std::string address(Call& c) {
    c.count(0, 0);
    return c.in.activation().address;
}

std::string arg(Call& c) {
    c.count(0, 2);
    const Args& a = c.in.activation().args;
    if (!c.has(0)) {
        size_t n = a.size();
        while (n > 0 && !a[n - 1]) --n;
        return std::to_string(n);
    }
    size_t i = c.size(0, 1);
    bool exists = i <= a.size() && a[i - 1].has_value();
    if (c.has(1)) {
        char o = c.option(1, "EO", 'E');
        return flag(o == 'E' ? exists : !exists);
    }
    return exists ? *a[i - 1] : std::string();
}

std::string condition(Call& c) {
    c.count(0, 1);
    char o = c.option(0, "CDIS", 'I');
    const ConditionInfo& ci = c.in.activation().condition;
    if (!ci.present) return {};
    switch (o) {
    case 'C':
        return ci.name;
    case 'D':
        return ci.description;
    case 'S':
        return ci.state;
    default:
        return ci.instruction;
    }
}

std::string errortext(Call& c) {
    c.count(1, 2);
    c.option(1, "NS", 'N');
    int64_t n = c.whole(0, 0);
    if (n > 99) c.bad("argument 1 must be 0 to 99, found " + c.str(0));
    return std::string(errorText(static_cast<int>(n)));
}

std::string queued(Call& c) {
    c.count(0, 0);
    return std::to_string(c.in.queue().size());
}

std::string show(Call& c) {
    c.count(1, 3);
    char o = c.option(0, "PLFCI", 'P');
    if (c.has(1)) {
        if (o == 'P') return flag(isRayStormPort(*c.args[1]));
        return "0";
    }
    // The only port a scene script can see is the renderer's.
    return o == 'P' ? "RAYSTORM.1" : "";
}

std::string sourceline(Call& c) {
    c.count(0, 1);
    const SourceFile& f = c.in.source();
    if (!c.has(0)) return std::to_string(f.lineCount());
    size_t n = c.size(0, 1);
    if (n > f.lineCount())
        c.bad("argument 1 is past the last line " + std::to_string(f.lineCount()));
    return std::string(f.line(static_cast<uint32_t>(n)));
}

std::string symbol(Call& c) {
    c.count(1, 1);
    std::string s = upperCase(c.str(0));
    if (s.empty() || !std::all_of(s.begin(), s.end(), isSymbolChar)) return "BAD";
    if ((s[0] >= '0' && s[0] <= '9') || s[0] == '.') return "LIT";
    bool exists = false;
    c.in.variableValue(s, &exists);
    return exists ? "VAR" : "LIT";
}

std::string trace(Call& c) {
    c.count(0, 1);
    std::string old = c.in.activation().trace;
    if (c.has(0)) {
        std::string s = upperCase(c.str(0));
        size_t i = 0;
        while (i < s.size() && (s[i] == '?' || s[i] == '!')) ++i;
        if (i < s.size() && std::string_view("ACEFILNOR").find(s[i]) == std::string_view::npos)
            c.bad("argument 1 is not a TRACE setting: " + quote(c.str(0)));
        c.in.activation().trace = s.empty() ? "N" : s;
    }
    return old;
}

std::string value(Call& c) {
    c.count(1, 3);
    if (c.has(2))
        c.bad("cannot reach the variable pool " + quote(*c.args[2]) +
              ": rsc has no external pools");
    std::string name = upperCase(c.str(0));
    if (name.empty() || !std::all_of(name.begin(), name.end(), isSymbolChar) ||
        (name[0] >= '0' && name[0] <= '9') || name[0] == '.')
        c.bad("argument 1 is not a variable name: " + quote(c.str(0)));
    bool exists = false;
    std::string old = c.in.variableValue(name, &exists);
    if (c.has(1)) c.in.assignSymbol(name, *c.args[1]);
    return old;
}

} // namespace

void addEnvironmentFunctions(Table& table) {
    table.insert({
        {"ADDRESS", address},
        {"ARG", arg},
        {"CONDITION", condition},
        {"ERRORTEXT", errortext},
        {"QUEUED", queued},
        {"SHOW", show},
        {"SOURCELINE", sourceline},
        {"SYMBOL", symbol},
        {"TRACE", trace},
        {"VALUE", value},
    });
}

} // namespace rs::rexx::builtin
