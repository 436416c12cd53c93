#include "rexx/errors.h"
#include "rexx/interpreter.h"
#include "rexx/lexer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <unordered_map>

namespace rs::rexx {

namespace {

// One call of a built-in function, with the argument checks every function shares.
struct Call {
    Interpreter& in;
    const std::string& name;
    const Args& args;
    SourceLocation where;

    [[noreturn]] void bad(const std::string& what) const { fail(40, name + " " + what, where); }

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

using Builtin = std::string (*)(Call&);

struct Word {
    size_t start, length;
};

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

std::string flag(bool b) {
    return b ? "1" : "0";
}

int hexDigit(char c) {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
}

// A hex or binary string as X2C and B2X take it: digits, blanks only between groups.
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

std::string hexOf(std::string_view bytes) {
    static const char* kHex = "0123456789ABCDEF";
    std::string out;
    for (unsigned char c : bytes) {
        out.push_back(kHex[c >> 4]);
        out.push_back(kHex[c & 15]);
    }
    return out;
}

std::string bytesOfHex(std::string digits) {
    if (digits.size() % 2) digits.insert(digits.begin(), '0');
    std::string out;
    for (size_t i = 0; i < digits.size(); i += 2)
        out.push_back(static_cast<char>(hexDigit(digits[i]) * 16 + hexDigit(digits[i + 1])));
    return out;
}

std::string hexOfBinary(std::string digits) {
    while (digits.size() % 4) digits.insert(digits.begin(), '0');
    static const char* kHex = "0123456789ABCDEF";
    std::string out;
    for (size_t i = 0; i < digits.size(); i += 4) {
        int v = 0;
        for (size_t j = 0; j < 4; ++j) v = v * 2 + (digits[i + j] - '0');
        out.push_back(kHex[v]);
    }
    return out;
}

std::string binaryOfHex(std::string_view hex) {
    std::string out;
    for (char c : hex) {
        int v = hexDigit(c);
        for (int b = 3; b >= 0; --b) out.push_back(((v >> b) & 1) ? '1' : '0');
    }
    return out;
}

// Unsigned big integer (as a Number) from bytes, and back.
Number numberOfBytes(std::string_view bytes) {
    Number n = fromInteger(0);
    for (unsigned char c : bytes)
        n = arithmetic(ArithOp::Add,
                       arithmetic(ArithOp::Multiply, n, fromInteger(256), kMaxDigits * 3),
                       fromInteger(c), kMaxDigits * 3);
    return n;
}

// The whole number in a Number as a string of digits (no exponent), if it is whole.
std::optional<std::string> integerDigits(const Number& n) {
    if (n.isZero()) return std::string("0");
    std::string c = n.coefficient;
    if (n.exponent >= 0) {
        if (n.exponent > kMaxDigits * 3) return std::nullopt;
        c.append(static_cast<size_t>(n.exponent), '0');
        return c;
    }
    size_t frac = static_cast<size_t>(-n.exponent);
    if (frac >= c.size()) return std::nullopt;
    for (size_t i = c.size() - frac; i < c.size(); ++i)
        if (c[i] != '0') return std::nullopt;
    c.resize(c.size() - frac);
    return c;
}

// Bytes of a non-negative decimal digit string, most significant first.
std::string bytesOfDecimal(std::string digits) {
    std::string out;
    while (!(digits.size() == 1 && digits[0] == '0') && !digits.empty()) {
        int rem = 0;
        std::string q;
        for (char c : digits) {
            int v = rem * 10 + (c - '0');
            q.push_back(static_cast<char>('0' + v / 256));
            rem = v % 256;
        }
        out.insert(out.begin(), static_cast<char>(rem));
        size_t nz = q.find_first_not_of('0');
        digits = nz == std::string::npos ? "0" : q.substr(nz);
    }
    return out;
}

// Two's complement: bytes of `n` (maybe negative) in exactly `len` bytes.
std::string bytesOfInteger(Call& c, const Number& n, std::optional<size_t> len) {
    auto digits = integerDigits(n);
    if (!digits) c.bad("argument 1 must be a whole number, found " + quote(c.str(0)));
    std::string bytes = bytesOfDecimal(*digits);
    if (n.negative && !n.isZero()) {
        if (!len) c.bad("needs a length for a negative number");
        // -x in len bytes is 256^len - x.
        std::string b(*len, '\0');
        std::string mag = bytes;
        if (mag.size() > *len) mag = mag.substr(mag.size() - *len);
        mag.insert(0, *len - mag.size(), '\0');
        int borrow = 0;
        for (size_t i = *len; i-- > 0;) {
            int v = 0 - static_cast<unsigned char>(mag[i]) - borrow;
            borrow = v < 0 ? 1 : 0;
            b[i] = static_cast<char>(v < 0 ? v + 256 : v);
        }
        return b;
    }
    if (!len) return bytes.empty() ? std::string(1, '\0') : bytes;
    if (bytes.size() > *len) return bytes.substr(bytes.size() - *len);
    return std::string(*len - bytes.size(), '\0') + bytes;
}

// Bytes to a decimal number; with `len`, the rightmost len bytes as a two's complement value.
std::string decimalOfBytes(Call& c, std::string bytes, std::optional<size_t> len) {
    bool negative = false;
    if (len) {
        if (*len == 0) return "0";
        if (bytes.size() > *len) bytes = bytes.substr(bytes.size() - *len);
        if (bytes.size() < *len) {
            bytes.insert(0, *len - bytes.size(), '\0');
        } else if (static_cast<unsigned char>(bytes[0]) & 0x80) {
            negative = true;
            // Magnitude of a negative value: invert and add one.
            for (char& b : bytes) b = static_cast<char>(~static_cast<unsigned char>(b));
            for (size_t i = bytes.size(); i-- > 0;) {
                unsigned char v = static_cast<unsigned char>(bytes[i]);
                bytes[i] = static_cast<char>(v + 1);
                if (v != 0xFF) break;
            }
        }
    }
    Number n = numberOfBytes(bytes);
    n.negative = negative && !n.isZero();
    if (static_cast<int>(n.coefficient.size()) + std::max<int64_t>(n.exponent, 0) >
        c.in.numeric().digits)
        c.bad("result has more digits than NUMERIC DIGITS " +
              std::to_string(c.in.numeric().digits));
    return (n.negative ? "-" : "") + *integerDigits(n);
}

std::string bitwise(Call& c, int op) {
    c.count(1, 3);
    std::string a = c.str(0);
    std::string b = c.strOr(1, "");
    bool padded = c.has(2);
    char pad = c.pad(2);
    if (a.size() < b.size()) std::swap(a, b);
    std::string out = a;
    for (size_t i = 0; i < a.size(); ++i) {
        if (i >= b.size() && !padded) break;
        unsigned char x = static_cast<unsigned char>(a[i]);
        unsigned char y = static_cast<unsigned char>(i < b.size() ? b[i] : pad);
        out[i] = static_cast<char>(op == 0 ? (x & y) : op == 1 ? (x | y) : (x ^ y));
    }
    return out;
}

// Math functions from rexxmathlib: computed in binary floating point, then given at most
// NUMERIC DIGITS (and never more than 16) significant digits.
std::string mathResult(Call& c, double v) {
    if (!std::isfinite(v)) c.bad("result is not a finite number");
    int digits = std::min(c.in.numeric().digits, 16);
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*e", digits - 1, v);
    Number n = *parseNumber(buf);
    while (n.coefficient.size() > 1 && n.coefficient.back() == '0') {
        n.coefficient.pop_back();
        ++n.exponent;
    }
    if (n.isZero()) return "0";
    return c.fmt(n);
}

double mathArg(Call& c, size_t i) {
    Number n = c.num(i);
    std::string s = formatNumber(n, {17, 0, false});
    return std::strtod(s.c_str(), nullptr);
}

std::string math(Call& c, double (*f)(double), double lo, double hi, bool openLow = false) {
    c.count(1, 1);
    double x = mathArg(c, 0);
    if (x < lo || x > hi || (openLow && x == lo))
        c.bad("argument " + c.str(0) + " is outside the function's domain");
    return mathResult(c, f(x));
}

// FORMAT(number, before, after, expp, expt) as ANSI REXX defines it.
std::string format(Call& c) {
    c.count(1, 5);
    const NumericSettings& ns = c.in.numeric();
    Number n = roundToDigits(c.num(0), ns.digits);
    if (c.args.size() == 1) return c.fmt(n);
    std::optional<int64_t> before, after, expp, expt;
    if (c.has(1)) before = c.whole(1, 1);
    if (c.has(2)) after = c.whole(2, 0);
    if (c.has(3)) expp = c.whole(3, 0);
    if (c.has(4)) expt = c.whole(4, 0);
    bool negative = n.negative && !n.isZero();
    if (n.isZero()) n = fromInteger(0);
    int64_t adj = n.isZero() ? 0 : n.adjusted();
    int64_t trigger = expt.value_or(ns.digits);
    bool exponential = false;
    if (!n.isZero()) {
        if (expt)
            exponential =
                *expt == 0 || adj + 1 > trigger || (n.exponent < 0 && -n.exponent > 2 * trigger);
        else
            exponential = adj >= ns.digits || adj < -6;
    }
    if (expp && *expp == 0) exponential = false;
    for (int attempt = 0; attempt < 2; ++attempt) {
        int64_t e = 0;
        if (exponential) {
            e = adj;
            if (ns.engineering) e = adj - (((adj % 3) + 3) % 3);
        }
        // The mantissa: coefficient with the point moved by e.
        Number m = n;
        m.negative = false;
        m.exponent -= e;
        if (after) {
            if (m.exponent < -*after) {
                int64_t keep = static_cast<int64_t>(m.coefficient.size()) + m.exponent + *after;
                if (keep <= 0) {
                    bool up = keep == 0 && m.coefficient[0] >= '5';
                    m.coefficient = up ? "1" : "0";
                    m.exponent = -*after;
                } else {
                    m = roundToDigits(m, static_cast<int>(keep));
                }
                if (exponential && !m.isZero() && m.adjusted() != adj - e && attempt == 0) {
                    // Rounding carried into a new digit (9.99 -> 10.0): one more time with it.
                    n = roundToDigits(n, static_cast<int>(m.coefficient.size()));
                    adj = n.adjusted();
                    continue;
                }
            }
            if (m.exponent > -*after) {
                m.coefficient.append(static_cast<size_t>(m.exponent + *after), '0');
                m.exponent = -*after;
            }
        }
        std::string digits = m.coefficient;
        int64_t frac = m.exponent < 0 ? -m.exponent : 0;
        if (m.exponent > 0) digits.append(static_cast<size_t>(m.exponent), '0');
        if (static_cast<int64_t>(digits.size()) <= frac)
            digits.insert(0, static_cast<size_t>(frac) - digits.size() + 1, '0');
        std::string intPart = digits.substr(0, digits.size() - static_cast<size_t>(frac));
        std::string fracPart = digits.substr(digits.size() - static_cast<size_t>(frac));
        bool allZero = std::all_of(digits.begin(), digits.end(), [](char ch) { return ch == '0'; });
        if (negative && !allZero) intPart.insert(0, "-");
        if (before) {
            if (static_cast<int64_t>(intPart.size()) > *before)
                c.bad("argument 2 (" + std::to_string(*before) +
                      ") is too small for the integer part " + intPart);
            intPart.insert(0, static_cast<size_t>(*before) - intPart.size(), ' ');
        }
        std::string out = intPart;
        if (!fracPart.empty()) out += "." + fracPart;
        if (exponential) {
            std::string ed = std::to_string(e < 0 ? -e : e);
            if (expp) {
                if (static_cast<int64_t>(ed.size()) > *expp)
                    c.bad("argument 4 (" + std::to_string(*expp) +
                          ") is too small for the exponent " + ed);
                ed.insert(0, static_cast<size_t>(*expp) - ed.size(), '0');
            }
            if (e == 0 && expp)
                out += std::string(static_cast<size_t>(*expp) + 2, ' ');
            else if (e != 0)
                out += std::string("E") + (e < 0 ? "-" : "+") + ed;
        }
        return out;
    }
    return c.fmt(n);
}

std::string translate(Call& c) {
    c.count(1, 4);
    std::string s = c.str(0);
    if (c.args.size() == 1) return upperCase(s);
    std::string out = c.strOr(1, "");
    std::string in;
    if (c.has(2)) {
        in = *c.args[2];
    } else {
        for (int i = 0; i < 256; ++i) in.push_back(static_cast<char>(i));
    }
    char pad = c.pad(3);
    for (char& ch : s) {
        size_t p = in.find(ch);
        if (p != std::string::npos) ch = p < out.size() ? out[p] : pad;
    }
    return s;
}

std::string datatype(Call& c) {
    c.count(1, 2);
    const std::string& s = c.str(0);
    if (!c.has(1)) return parseNumber(s) ? "NUM" : "CHAR";
    char t = c.option(1, "ABLMNSUWX", 'N');
    auto all = [&](auto pred) {
        return !s.empty() && std::all_of(s.begin(), s.end(), [&](char ch) {
            return pred(static_cast<unsigned char>(ch));
        });
    };
    switch (t) {
    case 'A':
        return flag(all([](unsigned char ch) { return std::isalnum(ch) != 0; }));
    case 'B':
        return flag(radixDigits(s, true).has_value());
    case 'L':
        return flag(all([](unsigned char ch) { return ch >= 'a' && ch <= 'z'; }));
    case 'M':
        return flag(all([](unsigned char ch) { return std::isalpha(ch) != 0; }));
    case 'N':
        return flag(parseNumber(s).has_value());
    case 'S':
        return flag(all([](unsigned char ch) { return isSymbolChar(static_cast<char>(ch)); }));
    case 'U':
        return flag(all([](unsigned char ch) { return ch >= 'A' && ch <= 'Z'; }));
    case 'W': {
        auto n = parseNumber(s);
        return flag(n && wholeNumber(*n, c.in.numeric().digits).has_value());
    }
    case 'X':
        return flag(radixDigits(s, false).has_value());
    }
    return "0";
}

std::string random(Call& c) {
    c.count(0, 3);
    int64_t min = 0, max = 999;
    if (c.args.size() == 1 && c.has(0)) {
        max = c.whole(0, 0);
    } else {
        min = c.wholeOr(0, 0, 0);
        max = c.wholeOr(1, 999, 0);
    }
    if (c.has(2)) c.in.seedRandom(static_cast<uint64_t>(c.whole(2, 0)));
    if (max < min)
        c.bad("maximum " + std::to_string(max) + " is below the minimum " + std::to_string(min));
    if (max - min > 100000)
        c.bad("range " + std::to_string(min) + ".." + std::to_string(max) +
              " is wider than 100000");
    uint64_t span = static_cast<uint64_t>(max - min) + 1;
    return std::to_string(min + static_cast<int64_t>(c.in.nextRandom() % span));
}

// ARexx's bit functions number bits from 0, the lowest bit of the last character.
std::string bitChange(Call& c, int how) {
    c.count(2, 2);
    std::string s = c.str(0);
    size_t bit = c.size(1, 0);
    if (bit >= s.size() * 8) c.bad("bit " + c.str(1) + " is past the end of the string");
    size_t byte = s.size() - 1 - bit / 8;
    unsigned char mask = static_cast<unsigned char>(1u << (bit % 8));
    unsigned char v = static_cast<unsigned char>(s[byte]);
    if (how == 3) return flag((v & mask) != 0);
    v = how == 0 ? (v | mask) : how == 1 ? (v & ~mask) : (v ^ mask);
    s[byte] = static_cast<char>(v);
    return s;
}

std::string bitCompare(Call& c) {
    c.count(2, 3);
    std::string a = c.str(0), b = c.str(1);
    char pad = c.has(2) ? c.pad(2) : '\0';
    size_t n = std::max(a.size(), b.size());
    // Shorter strings are padded on the left, so bit numbers line up from the right.
    a.insert(0, n - a.size(), pad);
    b.insert(0, n - b.size(), pad);
    for (size_t bit = 0; bit < n * 8; ++bit) {
        size_t byte = n - 1 - bit / 8;
        unsigned mask = 1u << (bit % 8);
        if ((static_cast<unsigned char>(a[byte]) & mask) !=
            (static_cast<unsigned char>(b[byte]) & mask))
            return std::to_string(bit);
    }
    return "-1";
}

std::string randu(Call& c) {
    c.count(0, 1);
    if (c.has(0)) c.in.seedRandom(static_cast<uint64_t>(c.whole(0, 0)));
    // 18 random decimal digits after the point, rounded to NUMERIC DIGITS.
    uint64_t v = c.in.nextRandom() % 1000000000000000000ULL;
    Number n;
    n.coefficient = std::to_string(v);
    n.exponent = -18;
    if (v == 0) n.coefficient = "0";
    return c.fmt(n);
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

std::string sandboxed(Call& c) {
    fail(48,
         c.name + " is not available in rsc: a scene compiler does not read or write files, "
                  "run programs, load libraries, wait, or look at the clock",
         c.where);
}

const std::unordered_map<std::string, Builtin>& table();

const std::unordered_map<std::string, Builtin>& builtinTable() {
    static const std::unordered_map<std::string, Builtin> kTable = {
        {"ABBREV",
         [](Call& c) {
             c.count(2, 3);
             const std::string& info = c.str(0);
             const std::string& ab = c.str(1);
             size_t min = c.sizeOr(2, ab.size(), 0);
             return flag(ab.size() >= min && info.compare(0, ab.size(), ab) == 0 &&
                         ab.size() <= info.size());
         }},
        {"ABS",
         [](Call& c) {
             c.count(1, 1);
             Number n = c.num(0);
             n.negative = false;
             return c.fmt(n);
         }},
        {"ADDRESS",
         [](Call& c) {
             c.count(0, 0);
             return c.in.activation().address;
         }},
        {"ARG",
         [](Call& c) {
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
         }},
        {"BITAND", [](Call& c) { return bitwise(c, 0); }},
        {"BITSET", [](Call& c) { return bitChange(c, 0); }},
        {"BITCLR", [](Call& c) { return bitChange(c, 1); }},
        {"BITCHG", [](Call& c) { return bitChange(c, 2); }},
        {"BITTST", [](Call& c) { return bitChange(c, 3); }},
        {"BITCOMP", bitCompare},
        {"RANDU", randu},
        {"BITOR", [](Call& c) { return bitwise(c, 1); }},
        {"BITXOR", [](Call& c) { return bitwise(c, 2); }},
        {"B2X",
         [](Call& c) {
             c.count(1, 1);
             auto d = radixDigits(c.str(0), true);
             if (!d) c.bad("argument 1 is not a binary string: " + quote(c.str(0)));
             return hexOfBinary(*d);
         }},
        {"B2C",
         [](Call& c) {
             c.count(1, 1);
             auto d = radixDigits(c.str(0), true);
             if (!d) c.bad("argument 1 is not a binary string: " + quote(c.str(0)));
             return bytesOfHex(hexOfBinary(*d));
         }},
        {"C2B",
         [](Call& c) {
             c.count(1, 1);
             return binaryOfHex(hexOf(c.str(0)));
         }},
        {"CENTER",
         [](Call& c) {
             c.count(2, 3);
             const std::string& s = c.str(0);
             size_t len = c.size(1, 0);
             char pad = c.pad(2);
             if (len >= s.size()) {
                 size_t left = (len - s.size()) / 2;
                 return std::string(left, pad) + s + std::string(len - s.size() - left, pad);
             }
             return s.substr((s.size() - len) / 2, len);
         }},
        {"CENTRE", [](Call& c) { return table().at("CENTER")(c); }},
        {"CHANGESTR",
         [](Call& c) {
             c.count(3, 3);
             const std::string &needle = c.str(0), &hay = c.str(1), &repl = c.str(2);
             if (needle.empty()) return hay;
             std::string out;
             size_t i = 0;
             for (size_t p; (p = hay.find(needle, i)) != std::string::npos; i = p + needle.size())
                 out += hay.substr(i, p - i) + repl;
             return out + hay.substr(i);
         }},
        {"COMPARE",
         [](Call& c) {
             c.count(2, 3);
             const std::string &a = c.str(0), &b = c.str(1);
             char pad = c.pad(2);
             size_t n = std::max(a.size(), b.size());
             for (size_t i = 0; i < n; ++i) {
                 char x = i < a.size() ? a[i] : pad, y = i < b.size() ? b[i] : pad;
                 if (x != y) return std::to_string(i + 1);
             }
             return std::string("0");
         }},
        {"COMPRESS",
         [](Call& c) {
             c.count(1, 2);
             std::string s = c.str(0);
             std::string list = c.strOr(1, " ");
             s.erase(std::remove_if(s.begin(), s.end(),
                                    [&](char ch) { return list.find(ch) != std::string::npos; }),
                     s.end());
             return s;
         }},
        {"CONDITION",
         [](Call& c) {
             c.count(0, 1);
             char o = c.option(0, "CDIS", 'I');
             const ConditionInfo& ci = c.in.activation().condition;
             if (!ci.present) return std::string();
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
         }},
        {"COPIES",
         [](Call& c) {
             c.count(2, 2);
             const std::string& s = c.str(0);
             size_t n = c.size(1, 0);
             if (s.size() * n > 100'000'000)
                 c.bad("result would be longer than 100000000 characters");
             std::string out;
             out.reserve(s.size() * n);
             for (size_t i = 0; i < n; ++i) out += s;
             return out;
         }},
        {"COUNTSTR",
         [](Call& c) {
             c.count(2, 2);
             const std::string &needle = c.str(0), &hay = c.str(1);
             if (needle.empty()) return std::string("0");
             size_t n = 0;
             for (size_t p = hay.find(needle); p != std::string::npos;
                  p = hay.find(needle, p + needle.size()))
                 ++n;
             return std::to_string(n);
         }},
        {"C2D",
         [](Call& c) {
             c.count(1, 2);
             std::optional<size_t> len;
             if (c.has(1)) len = c.size(1, 0);
             return decimalOfBytes(c, c.str(0), len);
         }},
        {"C2X",
         [](Call& c) {
             c.count(1, 1);
             return hexOf(c.str(0));
         }},
        {"DATATYPE", datatype},
        {"DELSTR",
         [](Call& c) {
             c.count(2, 3);
             std::string s = c.str(0);
             size_t n = c.size(1, 1);
             if (n > s.size()) return s;
             size_t len = c.sizeOr(2, s.size(), 0);
             return s.erase(n - 1, len);
         }},
        {"DELWORD",
         [](Call& c) {
             c.count(2, 3);
             const std::string& s = c.str(0);
             size_t n = c.size(1, 1);
             auto w = wordsOf(s);
             if (n > w.size()) return s;
             size_t len = c.sizeOr(2, w.size(), 0);
             if (len == 0) return s;
             size_t last = std::min(w.size(), n - 1 + len);
             size_t from = w[n - 1].start;
             size_t to = last < w.size() ? w[last].start : s.size();
             return s.substr(0, from) + s.substr(to);
         }},
        {"DIGITS",
         [](Call& c) {
             c.count(0, 0);
             return std::to_string(c.in.numeric().digits);
         }},
        {"D2C",
         [](Call& c) {
             c.count(1, 2);
             std::optional<size_t> len;
             if (c.has(1)) len = c.size(1, 0);
             return bytesOfInteger(c, roundToDigits(c.num(0), c.in.numeric().digits), len);
         }},
        {"D2X",
         [](Call& c) {
             c.count(1, 2);
             std::optional<size_t> len;
             if (c.has(1)) len = c.size(1, 0);
             Number n = roundToDigits(c.num(0), c.in.numeric().digits);
             if (!len) {
                 std::string hex = hexOf(bytesOfInteger(c, n, std::nullopt));
                 size_t nz = hex.find_first_not_of('0');
                 return nz == std::string::npos ? std::string("0") : hex.substr(nz);
             }
             std::string hex = hexOf(bytesOfInteger(c, n, (*len + 1) / 2));
             return hex.substr(hex.size() - *len);
         }},
        {"ERRORTEXT",
         [](Call& c) {
             c.count(1, 2);
             c.option(1, "NS", 'N');
             int64_t n = c.whole(0, 0);
             if (n > 99) c.bad("argument 1 must be 0 to 99, found " + c.str(0));
             return std::string(errorText(static_cast<int>(n)));
         }},
        {"FIND",
         [](Call& c) {
             c.count(2, 2);
             auto hay = wordsOf(c.str(0)), needle = wordsOf(c.str(1));
             const std::string &hs = c.str(0), &ns = c.str(1);
             if (needle.empty()) return std::string("0");
             for (size_t i = 0; i + needle.size() <= hay.size(); ++i) {
                 bool match = true;
                 for (size_t j = 0; j < needle.size() && match; ++j)
                     match = hs.compare(hay[i + j].start, hay[i + j].length, ns, needle[j].start,
                                        needle[j].length) == 0 &&
                             hay[i + j].length == needle[j].length;
                 if (match) return std::to_string(i + 1);
             }
             return std::string("0");
         }},
        {"FORM",
         [](Call& c) {
             c.count(0, 0);
             return std::string(c.in.numeric().engineering ? "ENGINEERING" : "SCIENTIFIC");
         }},
        {"FORMAT", format},
        {"FUZZ",
         [](Call& c) {
             c.count(0, 0);
             return std::to_string(c.in.numeric().fuzz);
         }},
        {"HASH",
         [](Call& c) {
             c.count(1, 1);
             unsigned sum = 0;
             for (unsigned char ch : c.str(0)) sum += ch;
             return std::to_string(sum % 256);
         }},
        {"INDEX",
         [](Call& c) {
             c.count(2, 3);
             size_t start = c.sizeOr(2, 1, 1);
             const std::string &hay = c.str(0), &needle = c.str(1);
             if (needle.empty() || start > hay.size()) return std::string("0");
             size_t p = hay.find(needle, start - 1);
             return std::to_string(p == std::string::npos ? 0 : p + 1);
         }},
        {"INSERT",
         [](Call& c) {
             c.count(2, 5);
             const std::string& ins = c.str(0);
             std::string target = c.str(1);
             size_t n = c.sizeOr(2, 0, 0);
             size_t len = c.sizeOr(3, ins.size(), 0);
             char pad = c.pad(4);
             std::string piece = ins.substr(0, std::min(len, ins.size()));
             piece.append(len - piece.size(), pad);
             if (target.size() < n) target.append(n - target.size(), pad);
             return target.substr(0, n) + piece + target.substr(n);
         }},
        {"LASTPOS",
         [](Call& c) {
             c.count(2, 3);
             const std::string &needle = c.str(0), &hay = c.str(1);
             size_t start = c.sizeOr(2, hay.size(), 1);
             if (needle.empty() || needle.size() > hay.size()) return std::string("0");
             size_t from = std::min(start, hay.size());
             if (from < needle.size()) return std::string("0");
             size_t p = hay.rfind(needle, from - needle.size());
             return std::to_string(p == std::string::npos ? 0 : p + 1);
         }},
        {"LEFT",
         [](Call& c) {
             c.count(2, 3);
             const std::string& s = c.str(0);
             size_t len = c.size(1, 0);
             char pad = c.pad(2);
             if (len <= s.size()) return s.substr(0, len);
             return s + std::string(len - s.size(), pad);
         }},
        {"LENGTH",
         [](Call& c) {
             c.count(1, 1);
             return std::to_string(c.str(0).size());
         }},
        {"MAX",
         [](Call& c) {
             c.count(1, SIZE_MAX);
             Number best = c.num(0);
             for (size_t i = 1; i < c.args.size(); ++i) {
                 Number n = c.num(i);
                 if (compareNumbers(n, best, {c.in.numeric().digits, 0, false}) > 0) best = n;
             }
             return c.fmt(best);
         }},
        {"MIN",
         [](Call& c) {
             c.count(1, SIZE_MAX);
             Number best = c.num(0);
             for (size_t i = 1; i < c.args.size(); ++i) {
                 Number n = c.num(i);
                 if (compareNumbers(n, best, {c.in.numeric().digits, 0, false}) < 0) best = n;
             }
             return c.fmt(best);
         }},
        {"OVERLAY",
         [](Call& c) {
             c.count(2, 5);
             const std::string& ov = c.str(0);
             std::string target = c.str(1);
             size_t n = c.sizeOr(2, 1, 1);
             size_t len = c.sizeOr(3, ov.size(), 0);
             char pad = c.pad(4);
             std::string piece = ov.substr(0, std::min(len, ov.size()));
             piece.append(len - piece.size(), pad);
             if (target.size() < n - 1) target.append(n - 1 - target.size(), pad);
             std::string out = target.substr(0, n - 1) + piece;
             if (n - 1 + len < target.size()) out += target.substr(n - 1 + len);
             return out;
         }},
        {"POS",
         [](Call& c) {
             c.count(2, 3);
             const std::string &needle = c.str(0), &hay = c.str(1);
             size_t start = c.sizeOr(2, 1, 1);
             if (needle.empty() || start > hay.size()) return std::string("0");
             size_t p = hay.find(needle, start - 1);
             return std::to_string(p == std::string::npos ? 0 : p + 1);
         }},
        {"QUEUED",
         [](Call& c) {
             c.count(0, 0);
             return std::to_string(c.in.queue().size());
         }},
        {"RANDOM", random},
        {"REVERSE",
         [](Call& c) {
             c.count(1, 1);
             std::string s = c.str(0);
             std::reverse(s.begin(), s.end());
             return s;
         }},
        {"RIGHT",
         [](Call& c) {
             c.count(2, 3);
             const std::string& s = c.str(0);
             size_t len = c.size(1, 0);
             char pad = c.pad(2);
             if (len <= s.size()) return s.substr(s.size() - len);
             return std::string(len - s.size(), pad) + s;
         }},
        {"SHOW", show},
        {"SIGN",
         [](Call& c) {
             c.count(1, 1);
             Number n = roundToDigits(c.num(0), c.in.numeric().digits);
             return std::string(n.isZero() ? "0" : n.negative ? "-1" : "1");
         }},
        {"SOURCELINE",
         [](Call& c) {
             c.count(0, 1);
             const SourceFile& f = c.in.source();
             if (!c.has(0)) return std::to_string(f.lineCount());
             size_t n = c.size(0, 1);
             if (n > f.lineCount())
                 c.bad("argument 1 is past the last line " + std::to_string(f.lineCount()));
             return std::string(f.line(static_cast<uint32_t>(n)));
         }},
        {"SPACE",
         [](Call& c) {
             c.count(1, 3);
             const std::string& s = c.str(0);
             size_t n = c.sizeOr(1, 1, 0);
             char pad = c.pad(2);
             std::string out;
             for (const Word& w : wordsOf(s)) {
                 if (!out.empty()) out.append(n, pad);
                 out += s.substr(w.start, w.length);
             }
             return out;
         }},
        {"STRIP",
         [](Call& c) {
             c.count(1, 3);
             const std::string& s = c.str(0);
             char o = c.option(1, "BLT", 'B');
             char ch = c.pad(2);
             size_t i = 0, j = s.size();
             if (o != 'T')
                 while (i < j && s[i] == ch) ++i;
             if (o != 'L')
                 while (j > i && s[j - 1] == ch) --j;
             return s.substr(i, j - i);
         }},
        {"SUBSTR",
         [](Call& c) {
             c.count(2, 4);
             const std::string& s = c.str(0);
             size_t n = c.size(1, 1);
             char pad = c.pad(3);
             size_t len = c.has(2) ? c.size(2, 0) : (n - 1 < s.size() ? s.size() - (n - 1) : 0);
             std::string out = n - 1 < s.size() ? s.substr(n - 1, len) : std::string();
             out.append(len - out.size(), pad);
             return out;
         }},
        {"SUBWORD",
         [](Call& c) {
             c.count(2, 3);
             const std::string& s = c.str(0);
             size_t n = c.size(1, 1);
             auto w = wordsOf(s);
             if (n > w.size()) return std::string();
             size_t len = c.sizeOr(2, w.size(), 0);
             if (len == 0) return std::string();
             size_t last = std::min(w.size(), n - 1 + len) - 1;
             return s.substr(w[n - 1].start, w[last].start + w[last].length - w[n - 1].start);
         }},
        {"SYMBOL",
         [](Call& c) {
             c.count(1, 1);
             std::string s = upperCase(c.str(0));
             if (s.empty() || !std::all_of(s.begin(), s.end(), isSymbolChar))
                 return std::string("BAD");
             if ((s[0] >= '0' && s[0] <= '9') || s[0] == '.') return std::string("LIT");
             bool exists = false;
             c.in.variableValue(s, &exists);
             return std::string(exists ? "VAR" : "LIT");
         }},
        {"TRACE",
         [](Call& c) {
             c.count(0, 1);
             std::string old = c.in.activation().trace;
             if (c.has(0)) {
                 std::string s = upperCase(c.str(0));
                 size_t i = 0;
                 while (i < s.size() && (s[i] == '?' || s[i] == '!')) ++i;
                 if (i < s.size() &&
                     std::string_view("ACEFILNOR").find(s[i]) == std::string_view::npos)
                     c.bad("argument 1 is not a TRACE setting: " + quote(c.str(0)));
                 c.in.activation().trace = s.empty() ? "N" : s;
             }
             return old;
         }},
        {"TRANSLATE", translate},
        {"TRIM",
         [](Call& c) {
             c.count(1, 1);
             std::string s = c.str(0);
             while (!s.empty() && isWhite(s.back())) s.pop_back();
             return s;
         }},
        {"TRUNC",
         [](Call& c) {
             c.count(1, 2);
             Number n = roundToDigits(c.num(0), c.in.numeric().digits);
             int64_t places = c.wholeOr(1, 0, 0);
             if (places > 100000) c.bad("argument 2 is too large: " + c.str(1));
             // Drop digits beyond the places, then write without exponent.
             if (n.exponent < -places) {
                 int64_t drop = -places - n.exponent;
                 if (drop >= static_cast<int64_t>(n.coefficient.size()))
                     n.coefficient = "0";
                 else
                     n.coefficient.resize(n.coefficient.size() - static_cast<size_t>(drop));
                 n.exponent = -places;
             }
             std::string digits = n.coefficient;
             if (n.exponent > 0) digits.append(static_cast<size_t>(n.exponent), '0');
             size_t frac = static_cast<size_t>(places);
             size_t have = n.exponent < 0 ? static_cast<size_t>(-n.exponent) : 0;
             digits.append(frac - have, '0');
             if (digits.size() <= frac) digits.insert(0, frac - digits.size() + 1, '0');
             std::string out = digits.substr(0, digits.size() - frac);
             size_t nz = out.find_first_not_of('0');
             out = nz == std::string::npos ? "0" : out.substr(nz);
             if (frac) out += "." + digits.substr(digits.size() - frac);
             bool zero =
                 std::all_of(digits.begin(), digits.end(), [](char ch) { return ch == '0'; });
             return (n.negative && !zero ? "-" : "") + out;
         }},
        {"UPPER",
         [](Call& c) {
             c.count(1, 1);
             return upperCase(c.str(0));
         }},
        {"VALUE",
         [](Call& c) {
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
         }},
        {"VERIFY",
         [](Call& c) {
             c.count(2, 4);
             const std::string &s = c.str(0), &ref = c.str(1);
             char o = c.option(2, "NM", 'N');
             size_t start = c.sizeOr(3, 1, 1);
             for (size_t i = start - 1; i < s.size(); ++i) {
                 bool in = ref.find(s[i]) != std::string::npos;
                 if ((o == 'N') != in) return std::to_string(i + 1);
             }
             return std::string("0");
         }},
        {"WORD",
         [](Call& c) {
             c.count(2, 2);
             const std::string& s = c.str(0);
             size_t n = c.size(1, 1);
             auto w = wordsOf(s);
             return n > w.size() ? std::string() : s.substr(w[n - 1].start, w[n - 1].length);
         }},
        {"WORDINDEX",
         [](Call& c) {
             c.count(2, 2);
             size_t n = c.size(1, 1);
             auto w = wordsOf(c.str(0));
             return std::to_string(n > w.size() ? 0 : w[n - 1].start + 1);
         }},
        {"WORDLENGTH",
         [](Call& c) {
             c.count(2, 2);
             size_t n = c.size(1, 1);
             auto w = wordsOf(c.str(0));
             return std::to_string(n > w.size() ? 0 : w[n - 1].length);
         }},
        {"WORDPOS",
         [](Call& c) {
             c.count(2, 3);
             const std::string &ps = c.str(0), &hs = c.str(1);
             auto needle = wordsOf(ps), hay = wordsOf(hs);
             size_t start = c.sizeOr(2, 1, 1);
             if (needle.empty()) return std::string("0");
             for (size_t i = start - 1; i + needle.size() <= hay.size(); ++i) {
                 bool match = true;
                 for (size_t j = 0; j < needle.size() && match; ++j)
                     match = hay[i + j].length == needle[j].length &&
                             hs.compare(hay[i + j].start, hay[i + j].length, ps, needle[j].start,
                                        needle[j].length) == 0;
                 if (match) return std::to_string(i + 1);
             }
             return std::string("0");
         }},
        {"WORDS",
         [](Call& c) {
             c.count(1, 1);
             return std::to_string(wordsOf(c.str(0)).size());
         }},
        {"XRANGE",
         [](Call& c) {
             c.count(0, 2);
             unsigned char a = 0, b = 255;
             if (c.has(0)) {
                 if (c.args[0]->size() != 1) c.bad("argument 1 must be a single character");
                 a = static_cast<unsigned char>((*c.args[0])[0]);
             }
             if (c.has(1)) {
                 if (c.args[1]->size() != 1) c.bad("argument 2 must be a single character");
                 b = static_cast<unsigned char>((*c.args[1])[0]);
             }
             std::string out;
             for (unsigned v = a;; v = (v + 1) & 255) {
                 out.push_back(static_cast<char>(v));
                 if (v == b) break;
             }
             return out;
         }},
        {"X2B",
         [](Call& c) {
             c.count(1, 1);
             auto d = radixDigits(c.str(0), false);
             if (!d) c.bad("argument 1 is not a hexadecimal string: " + quote(c.str(0)));
             return binaryOfHex(*d);
         }},
        {"X2C",
         [](Call& c) {
             c.count(1, 1);
             auto d = radixDigits(c.str(0), false);
             if (!d) c.bad("argument 1 is not a hexadecimal string: " + quote(c.str(0)));
             return bytesOfHex(*d);
         }},
        {"X2D",
         [](Call& c) {
             c.count(1, 2);
             auto d = radixDigits(c.str(0), false);
             if (!d) c.bad("argument 1 is not a hexadecimal string: " + quote(c.str(0)));
             if (!c.has(1)) {
                 std::string bytes = bytesOfHex(*d);
                 return decimalOfBytes(c, bytes, std::nullopt);
             }
             size_t len = c.size(1, 0);
             if (len == 0) return std::string("0");
             std::string hex = *d;
             if (hex.size() > len) hex = hex.substr(hex.size() - len);
             bool negative = hexDigit(hex[0]) >= 8 && hex.size() == len;
             // Sign-extend to whole bytes so the two's complement arithmetic below applies.
             std::string ext = hex;
             if (ext.size() % 2) ext.insert(ext.begin(), negative ? 'F' : '0');
             if (hex.size() < len) ext.insert(0, std::string((len - hex.size()) % 2, '0'));
             std::string bytes = bytesOfHex(ext);
             return decimalOfBytes(c, bytes,
                                   negative ? std::optional<size_t>(bytes.size()) : std::nullopt);
         }},
        {"SIN",
         [](Call& c) {
             return math(
                 c, [](double x) { return std::sin(x); }, -1e15, 1e15);
         }},
        {"COS",
         [](Call& c) {
             return math(
                 c, [](double x) { return std::cos(x); }, -1e15, 1e15);
         }},
        {"TAN",
         [](Call& c) {
             return math(
                 c, [](double x) { return std::tan(x); }, -1e15, 1e15);
         }},
        {"ASIN",
         [](Call& c) {
             return math(
                 c, [](double x) { return std::asin(x); }, -1, 1);
         }},
        {"ACOS",
         [](Call& c) {
             return math(
                 c, [](double x) { return std::acos(x); }, -1, 1);
         }},
        {"ATAN",
         [](Call& c) {
             return math(
                 c, [](double x) { return std::atan(x); }, -HUGE_VAL, HUGE_VAL);
         }},
        {"SQRT",
         [](Call& c) {
             return math(
                 c, [](double x) { return std::sqrt(x); }, 0, HUGE_VAL);
         }},
        {"EXP",
         [](Call& c) {
             return math(
                 c, [](double x) { return std::exp(x); }, -HUGE_VAL, 700);
         }},
        {"LOG",
         [](Call& c) {
             return math(
                 c, [](double x) { return std::log(x); }, 0, HUGE_VAL, true);
         }},
        {"LOG10",
         [](Call& c) {
             return math(
                 c, [](double x) { return std::log10(x); }, 0, HUGE_VAL, true);
         }},
        {"POW",
         [](Call& c) {
             c.count(2, 2);
             double x = mathArg(c, 0), y = mathArg(c, 1);
             if (x < 0 && std::floor(y) != y)
                 c.bad("cannot raise the negative " + c.str(0) + " to the fractional power " +
                       c.str(1));
             if (x == 0 && y < 0) c.bad("cannot raise 0 to a negative power");
             return mathResult(c, std::pow(x, y));
         }},
    };
    return kTable;
}

const std::unordered_map<std::string, Builtin>& table() {
    return builtinTable();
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

} // namespace

std::optional<std::string> callBuiltin(Interpreter& in, const std::string& name, const Args& args,
                                       const SourceLocation& where) {
    Call call{in, name, args, where};
    const auto& t = table();
    auto it = t.find(name);
    if (it != t.end()) return it->second(call);
    if (isSandboxed(name)) return sandboxed(call);
    return std::nullopt;
}

} // namespace rs::rexx
