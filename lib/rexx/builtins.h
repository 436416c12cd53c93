// rexx: the built-in functions, internal to lib/rexx. Each family (strings, words,
// conversions and bits, numbers, math, the program's environment) lives in its own
// builtins_*.cpp as one small function per built-in and adds them to the table; a Call carries
// the argument checks every function shares, so each function reads as what it computes.
#pragma once

#include "rexx/errors.h"
#include "rexx/interpreter.h"

#include <cctype>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace rs::rexx::builtin {

// One call of a built-in function, with the argument checks every function shares. Every
// failed check is REXX error 40 naming the function and the argument.
struct Call {
    Interpreter& in;
    const std::string& name;
    const Args& args;
    SourceLocation where;

    [[noreturn]] void bad(const std::string& what) const { fail(40, name + " " + what, where); }

    // Between min and max arguments, the first min of them given.
    void count(size_t min, size_t max) const {
        size_t n = args.size();
        if (n < min || n > max) {
            std::string range =
                min == max ? std::to_string(min)
                           : (max == SIZE_MAX ? std::to_string(min) + " or more"
                                              : std::to_string(min) + " to " + std::to_string(max));
            bad("takes " + range + " argument" + (max == 1 && min == 1 ? "" : "s") + ", got " +
                std::to_string(n));
        }
        for (size_t i = 0; i < min; ++i)
            if (!args[i]) bad("argument " + std::to_string(i + 1) + " is missing");
    }
    bool has(size_t i) const { return i < args.size() && args[i].has_value(); }
    const std::string& str(size_t i) const {
        if (!has(i)) bad("argument " + std::to_string(i + 1) + " is missing");
        return *args[i];
    }
    std::string strOr(size_t i, std::string fallback) const { return has(i) ? *args[i] : fallback; }

    Number num(size_t i) const {
        auto n = parseNumber(str(i));
        if (!n)
            bad("argument " + std::to_string(i + 1) + " must be a number, found " + quote(str(i)));
        return *n;
    }
    int64_t whole(size_t i, int64_t min) const {
        auto n = parseNumber(str(i));
        auto w = n ? wholeNumber(*n, in.numeric().digits) : std::nullopt;
        if (!w)
            bad("argument " + std::to_string(i + 1) + " must be a whole number, found " +
                quote(str(i)));
        if (*w < min)
            bad("argument " + std::to_string(i + 1) + " must be " + std::to_string(min) +
                " or more, found " + str(i));
        return *w;
    }
    int64_t wholeOr(size_t i, int64_t fallback, int64_t min) const {
        return has(i) ? whole(i, min) : fallback;
    }
    // Lengths and positions become string sizes; anything this large cannot be a string.
    size_t size(size_t i, int64_t min) const {
        int64_t v = whole(i, min);
        if (v > 100'000'000) bad("argument " + std::to_string(i + 1) + " is too large: " + str(i));
        return static_cast<size_t>(v);
    }
    size_t sizeOr(size_t i, size_t fallback, int64_t min) const {
        return has(i) ? size(i, min) : fallback;
    }
    char pad(size_t i) const {
        if (!has(i)) return ' ';
        if (args[i]->size() != 1)
            bad("argument " + std::to_string(i + 1) + " must be a single character, found " +
                quote(*args[i]));
        return (*args[i])[0];
    }
    char option(size_t i, std::string_view allowed, char fallback) const {
        if (!has(i)) return fallback;
        if (args[i]->empty())
            bad("argument " + std::to_string(i + 1) + " must be one of " + std::string(allowed));
        char c = static_cast<char>(std::toupper(static_cast<unsigned char>((*args[i])[0])));
        if (allowed.find(c) == std::string_view::npos)
            bad("argument " + std::to_string(i + 1) + " must start with one of " +
                std::string(allowed) + ", found " + quote(*args[i]));
        return c;
    }
    std::string fmt(const Number& n) const { return formatNumber(n, in.numeric()); }
};

using Function = std::string (*)(Call&);
using Table = std::unordered_map<std::string, Function>;

// Each family adds its functions to the table, under the names scripts call them by.
void addStringFunctions(Table& table);
void addWordFunctions(Table& table);
void addConversionFunctions(Table& table);
void addNumberFunctions(Table& table);
void addMathFunctions(Table& table);
void addEnvironmentFunctions(Table& table);

// Helpers more than one family uses.
inline std::string flag(bool b) {
    return b ? "1" : "0";
}

struct Word {
    size_t start, length;
};
// The blank-delimited words of `s`, where each starts and how long it is.
std::vector<Word> wordsOf(std::string_view s);

// A hexadecimal digit's value, or -1.
int hexDigit(char c);

// A hex or binary string as X2C and B2X take it: the digits, without the blanks allowed
// between groups; nothing when it is not one.
std::optional<std::string> radixDigits(std::string_view s, bool binary);

} // namespace rs::rexx::builtin
