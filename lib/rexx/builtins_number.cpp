// The number functions: NUMERIC settings, sign and size, FORMAT and TRUNC, and the random
// numbers (RANDOM, ARexx's RANDU) from the interpreter's own generator.
#include "rexx/builtins.h"

#include <algorithm>

namespace rs::rexx::builtin {

namespace {

std::string abs(Call& c) {
    c.count(1, 1);
    Number n = c.num(0);
    n.negative = false;
    return c.fmt(n);
}

std::string digits(Call& c) {
    c.count(0, 0);
    return std::to_string(c.in.numeric().digits);
}

std::string form(Call& c) {
    c.count(0, 0);
    return c.in.numeric().engineering ? "ENGINEERING" : "SCIENTIFIC";
}

std::string fuzz(Call& c) {
    c.count(0, 0);
    return std::to_string(c.in.numeric().fuzz);
}

// FORMAT's arguments 2 to 5; each is absent or a whole number.
struct FormatLayout {
    std::optional<int64_t> before, after, expp, expt;
};

// FORMAT's choice: exponential notation or not, for n rounded to DIGITS.
bool formatIsExponential(const Number& n, const FormatLayout& layout, const NumericSettings& ns) {
    bool exponential = false;
    if (!n.isZero()) {
        int64_t adj = n.adjusted();
        if (layout.expt) {
            int64_t trigger = *layout.expt;
            exponential = *layout.expt == 0 || adj + 1 > trigger ||
                          (n.exponent < 0 && -n.exponent > 2 * trigger);
        } else {
            exponential = adj >= ns.digits || adj < -6;
        }
    }
    if (layout.expp && *layout.expp == 0) exponential = false;
    return exponential;
}

// The mantissa m = n / 10^e rounded to AFTER places (or padded to them). Nothing when the
// rounding carried into a new digit (9.99 -> 10.0) and moved n's exponent: then n is rounded
// to m's digits and the caller tries once more.
std::optional<Number> formatMantissa(Number& n, int64_t e, bool exponential,
                                     const FormatLayout& layout, bool retry) {
    Number m = n;
    m.negative = false;
    m.exponent -= e;
    if (!layout.after) return m;
    int64_t after = *layout.after;
    if (m.exponent < -after) {
        int64_t keep = static_cast<int64_t>(m.coefficient.size()) + m.exponent + after;
        if (keep <= 0) {
            bool up = keep == 0 && m.coefficient[0] >= '5';
            m.coefficient = up ? "1" : "0";
            m.exponent = -after;
        } else {
            m = roundToDigits(m, static_cast<int>(keep));
        }
        if (exponential && !m.isZero() && m.adjusted() != n.adjusted() - e && retry) {
            n = roundToDigits(n, static_cast<int>(m.coefficient.size()));
            return std::nullopt;
        }
    }
    if (m.exponent > -after) {
        m.coefficient.append(static_cast<size_t>(m.exponent + after), '0');
        m.exponent = -after;
    }
    return m;
}

// FORMAT's text for mantissa m and exponent e: the integer part padded to BEFORE, the
// fraction, and the exponent padded to EXPP.
std::string formatText(Call& c, const Number& m, int64_t e, bool negative, bool exponential,
                       const FormatLayout& layout) {
    std::string digits = m.coefficient;
    int64_t frac = m.exponent < 0 ? -m.exponent : 0;
    if (m.exponent > 0) digits.append(static_cast<size_t>(m.exponent), '0');
    if (static_cast<int64_t>(digits.size()) <= frac)
        digits.insert(0, static_cast<size_t>(frac) - digits.size() + 1, '0');
    std::string intPart = digits.substr(0, digits.size() - static_cast<size_t>(frac));
    std::string fracPart = digits.substr(digits.size() - static_cast<size_t>(frac));
    bool allZero = std::all_of(digits.begin(), digits.end(), [](char ch) { return ch == '0'; });
    if (negative && !allZero) intPart.insert(0, "-");
    if (layout.before) {
        if (static_cast<int64_t>(intPart.size()) > *layout.before)
            c.bad("argument 2 (" + std::to_string(*layout.before) +
                  ") is too small for the integer part " + intPart);
        intPart.insert(0, static_cast<size_t>(*layout.before) - intPart.size(), ' ');
    }
    std::string out = intPart;
    if (!fracPart.empty()) out += "." + fracPart;
    if (exponential) {
        std::string ed = std::to_string(e < 0 ? -e : e);
        if (layout.expp) {
            if (static_cast<int64_t>(ed.size()) > *layout.expp)
                c.bad("argument 4 (" + std::to_string(*layout.expp) +
                      ") is too small for the exponent " + ed);
            ed.insert(0, static_cast<size_t>(*layout.expp) - ed.size(), '0');
        }
        if (e == 0 && layout.expp)
            out += std::string(static_cast<size_t>(*layout.expp) + 2, ' ');
        else if (e != 0)
            out += std::string("E") + (e < 0 ? "-" : "+") + ed;
    }
    return out;
}

// FORMAT(number, before, after, expp, expt) as ANSI REXX defines it.
std::string format(Call& c) {
    c.count(1, 5);
    const NumericSettings& ns = c.in.numeric();
    Number n = roundToDigits(c.num(0), ns.digits);
    if (c.args.size() == 1) return c.fmt(n);
    FormatLayout layout;
    if (c.has(1)) layout.before = c.whole(1, 1);
    if (c.has(2)) layout.after = c.whole(2, 0);
    if (c.has(3)) layout.expp = c.whole(3, 0);
    if (c.has(4)) layout.expt = c.whole(4, 0);
    bool negative = n.negative && !n.isZero();
    if (n.isZero()) n = fromInteger(0);
    bool exponential = formatIsExponential(n, layout, ns);
    for (int attempt = 0; attempt < 2; ++attempt) {
        int64_t e = 0;
        if (exponential) {
            int64_t adj = n.isZero() ? 0 : n.adjusted();
            e = ns.engineering ? adj - (((adj % 3) + 3) % 3) : adj;
        }
        std::optional<Number> m = formatMantissa(n, e, exponential, layout, attempt == 0);
        if (!m) continue;
        return formatText(c, *m, e, negative, exponential, layout);
    }
    return c.fmt(n);
}

std::string max(Call& c) {
    c.count(1, SIZE_MAX);
    Number best = c.num(0);
    for (size_t i = 1; i < c.args.size(); ++i) {
        Number n = c.num(i);
        if (compareNumbers(n, best, {c.in.numeric().digits, 0, false}) > 0) best = n;
    }
    return c.fmt(best);
}

std::string min(Call& c) {
    c.count(1, SIZE_MAX);
    Number best = c.num(0);
    for (size_t i = 1; i < c.args.size(); ++i) {
        Number n = c.num(i);
        if (compareNumbers(n, best, {c.in.numeric().digits, 0, false}) < 0) best = n;
    }
    return c.fmt(best);
}

std::string sign(Call& c) {
    c.count(1, 1);
    Number n = roundToDigits(c.num(0), c.in.numeric().digits);
    return n.isZero() ? "0" : n.negative ? "-1" : "1";
}

std::string trunc(Call& c) {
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
    bool zero = std::all_of(digits.begin(), digits.end(), [](char ch) { return ch == '0'; });
    return (n.negative && !zero ? "-" : "") + out;
}

std::string random(Call& c) {
    c.count(0, 3);
    int64_t lo = 0, hi = 999;
    if (c.args.size() == 1 && c.has(0)) {
        hi = c.whole(0, 0);
    } else {
        lo = c.wholeOr(0, 0, 0);
        hi = c.wholeOr(1, 999, 0);
    }
    if (c.has(2)) c.in.seedRandom(static_cast<uint64_t>(c.whole(2, 0)));
    if (hi < lo)
        c.bad("maximum " + std::to_string(hi) + " is below the minimum " + std::to_string(lo));
    if (hi - lo > 100000)
        c.bad("range " + std::to_string(lo) + ".." + std::to_string(hi) + " is wider than 100000");
    uint64_t span = static_cast<uint64_t>(hi - lo) + 1;
    return std::to_string(lo + static_cast<int64_t>(c.in.nextRandom() % span));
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

} // namespace

void addNumberFunctions(Table& table) {
    table.insert({
        {"ABS", abs},
        {"DIGITS", digits},
        {"FORM", form},
        {"FORMAT", format},
        {"FUZZ", fuzz},
        {"MAX", max},
        {"MIN", min},
        {"SIGN", sign},
        {"TRUNC", trunc},
        {"RANDOM", random},
        {"RANDU", randu},
    });
}

} // namespace rs::rexx::builtin
