#include "rexx/number.h"

#include "rexx/errors.h"

#include <algorithm>

namespace rs::rexx {

namespace {

// REXX exponents have at most nine digits.
constexpr int64_t kMaxExponent = 999999999;

bool isBlank(char c) {
    return c == ' ' || c == '\t';
}

void stripLeadingZeros(std::string& s) {
    size_t i = 0;
    while (i + 1 < s.size() && s[i] == '0') ++i;
    s.erase(0, i);
    if (s.empty()) s = "0";
}

// Magnitude helpers on digit strings without leading zeros.
int compareMagnitude(const std::string& a, const std::string& b) {
    if (a.size() != b.size()) return a.size() < b.size() ? -1 : 1;
    int c = a.compare(b);
    return c < 0 ? -1 : (c > 0 ? 1 : 0);
}

std::string addMagnitude(const std::string& a, const std::string& b) {
    std::string r(std::max(a.size(), b.size()) + 1, '0');
    int carry = 0;
    for (size_t i = 0; i < r.size(); ++i) {
        int d = carry;
        if (i < a.size()) d += a[a.size() - 1 - i] - '0';
        if (i < b.size()) d += b[b.size() - 1 - i] - '0';
        r[r.size() - 1 - i] = static_cast<char>('0' + d % 10);
        carry = d / 10;
    }
    stripLeadingZeros(r);
    return r;
}

// a - b with a >= b.
std::string subtractMagnitude(const std::string& a, const std::string& b) {
    std::string r = a;
    int borrow = 0;
    for (size_t i = 0; i < r.size(); ++i) {
        int d = (r[r.size() - 1 - i] - '0') - borrow;
        if (i < b.size()) d -= b[b.size() - 1 - i] - '0';
        borrow = d < 0 ? 1 : 0;
        if (d < 0) d += 10;
        r[r.size() - 1 - i] = static_cast<char>('0' + d);
    }
    stripLeadingZeros(r);
    return r;
}

std::string multiplyMagnitude(const std::string& a, const std::string& b) {
    std::vector<int> acc(a.size() + b.size(), 0);
    for (size_t i = 0; i < a.size(); ++i) {
        int da = a[a.size() - 1 - i] - '0';
        if (da == 0) continue;
        for (size_t j = 0; j < b.size(); ++j) acc[i + j] += da * (b[b.size() - 1 - j] - '0');
        // Keep the accumulators small so long operands cannot overflow an int.
        for (size_t k = i; k < acc.size() - 1; ++k) {
            if (acc[k] < 10) continue;
            acc[k + 1] += acc[k] / 10;
            acc[k] %= 10;
        }
    }
    std::string r(acc.size(), '0');
    for (size_t i = 0; i < acc.size(); ++i) r[acc.size() - 1 - i] = static_cast<char>('0' + acc[i]);
    stripLeadingZeros(r);
    return r;
}

// Long division; returns quotient and leaves the remainder in `rem`.
std::string divideMagnitude(const std::string& a, const std::string& b, std::string& rem) {
    std::string q;
    q.reserve(a.size());
    std::string r = "0";
    for (char c : a) {
        if (r == "0") r.clear();
        r.push_back(c);
        stripLeadingZeros(r);
        int digit = 0;
        while (compareMagnitude(r, b) >= 0) {
            r = subtractMagnitude(r, b);
            ++digit;
        }
        q.push_back(static_cast<char>('0' + digit));
    }
    stripLeadingZeros(q);
    rem = r;
    return q;
}

Number zero() {
    return Number{};
}

// Rounds away every digit below 10^position, half away from zero.
Number roundAt(Number n, int64_t position) {
    if (n.exponent >= position) return n;
    int64_t drop = position - n.exponent;
    int64_t len = static_cast<int64_t>(n.coefficient.size());
    if (drop > len) return zero();
    bool up = n.coefficient[static_cast<size_t>(len - drop)] >= '5';
    n.coefficient.resize(static_cast<size_t>(len - drop));
    if (n.coefficient.empty()) n.coefficient = "0";
    n.exponent = position;
    if (up) n.coefficient = addMagnitude(n.coefficient, "1");
    if (n.coefficient == "0") return zero();
    return n;
}

Number normalizedZero(Number n) {
    if (n.isZero()) return zero();
    return n;
}

// Operands are cut (not rounded) to digits+1 significant digits, the extra one being
// REXX's guard digit.
Number truncateOperand(Number n, int digits) {
    size_t keep = static_cast<size_t>(digits) + 1;
    if (n.coefficient.size() > keep) {
        n.exponent += static_cast<int64_t>(n.coefficient.size() - keep);
        n.coefficient.resize(keep);
    }
    return n;
}

void checkRange(const Number& n) {
    if (n.isZero()) return;
    int64_t adj = n.adjusted();
    if (adj > kMaxExponent) fail(42, "exponent of the result exceeds 999999999");
    if (adj < -kMaxExponent) fail(42, "exponent of the result is below -999999999");
}

Number finish(Number n, int digits) {
    n = normalizedZero(roundToDigits(std::move(n), digits));
    checkRange(n);
    return n;
}

// Drops every digit below 10^position (no rounding); the exponent becomes `position`.
Number truncateAt(Number n, int64_t position) {
    if (n.exponent >= position) return n;
    int64_t drop = position - n.exponent;
    int64_t len = static_cast<int64_t>(n.coefficient.size());
    n.coefficient = drop >= len ? "0" : n.coefficient.substr(0, static_cast<size_t>(len - drop));
    n.exponent = position;
    return n;
}

// Addition as Regina does it: both operands keep digits+1 digits counted from the larger
// one, and the sum is rounded to `digits` digits counted from there too, so a cancellation
// does not invent digits below the operands' precision.
Number add(Number a, Number b, int digits) {
    if (a.isZero() && b.isZero()) return zero();
    int64_t top = a.isZero()   ? b.adjusted()
                  : b.isZero() ? a.adjusted()
                               : std::max(a.adjusted(), b.adjusted());
    // A zero operand adds nothing, not even trailing zeros.
    if (a.isZero()) a.exponent = b.exponent;
    if (b.isZero()) b.exponent = a.exponent;
    a = truncateAt(std::move(a), top - digits);
    b = truncateAt(std::move(b), top - digits);
    int64_t e = std::min(a.exponent, b.exponent);
    std::string ma = a.coefficient + std::string(static_cast<size_t>(a.exponent - e), '0');
    std::string mb = b.coefficient + std::string(static_cast<size_t>(b.exponent - e), '0');
    stripLeadingZeros(ma);
    stripLeadingZeros(mb);
    Number r;
    r.exponent = e;
    if (a.negative == b.negative) {
        r.coefficient = addMagnitude(ma, mb);
        r.negative = a.negative;
    } else if (compareMagnitude(ma, mb) >= 0) {
        r.coefficient = subtractMagnitude(ma, mb);
        r.negative = a.negative;
    } else {
        r.coefficient = subtractMagnitude(mb, ma);
        r.negative = b.negative;
    }
    if (r.isZero()) return zero();
    r = roundAt(std::move(r), top - digits + 1);
    return finish(std::move(r), digits);
}

Number multiply(Number a, Number b, int digits) {
    a = truncateOperand(std::move(a), digits);
    b = truncateOperand(std::move(b), digits);
    if (a.isZero() || b.isZero()) return zero();
    Number r;
    r.coefficient = multiplyMagnitude(a.coefficient, b.coefficient);
    r.exponent = a.exponent + b.exponent;
    r.negative = a.negative != b.negative;
    return finish(std::move(r), digits);
}

// Quotient rounded to `digits`, trailing zeros kept (the caller decides what to strip).
Number divideRounded(Number a, Number b, int digits, bool* exact = nullptr) {
    if (b.isZero()) fail(42, "division by zero");
    a = truncateOperand(std::move(a), digits);
    b = truncateOperand(std::move(b), digits);
    if (a.isZero()) return zero();
    int64_t lenA = static_cast<int64_t>(a.coefficient.size());
    int64_t lenB = static_cast<int64_t>(b.coefficient.size());
    // Enough extra digits for digits+1 significant quotient digits; the last one rounds.
    int64_t k = std::max<int64_t>(0, digits + 1 - (lenA - lenB));
    std::string rem;
    Number r;
    r.coefficient = divideMagnitude(a.coefficient + std::string(static_cast<size_t>(k), '0'),
                                    b.coefficient, rem);
    r.exponent = a.exponent - b.exponent - k;
    r.negative = a.negative != b.negative;
    if (exact) {
        *exact = rem == "0";
        for (size_t i = static_cast<size_t>(digits); *exact && i < r.coefficient.size(); ++i)
            if (r.coefficient[i] != '0') *exact = false;
    }
    return finish(std::move(r), digits);
}

// A quotient loses its trailing zeros after the point; an exact one also those before it
// down to the exponent the operands imply (1910 / 1E-6 is 1.910E+9), as Regina does.
Number divide(const Number& a, const Number& b, int digits) {
    bool exact = false;
    Number r = divideRounded(a, b, digits, &exact);
    int64_t ideal = 0;
    if (exact)
        ideal = std::max<int64_t>(0, truncateOperand(a, digits).exponent -
                                         truncateOperand(b, digits).exponent);
    while (r.coefficient.size() > 1 && r.coefficient.back() == '0' && r.exponent < ideal) {
        r.coefficient.pop_back();
        ++r.exponent;
    }
    return r;
}

// Integer quotient and remainder of a / b, as REXX's % and // define them.
void divideInteger(Number a, Number b, int digits, Number* quotient, Number* remainder) {
    if (b.isZero()) fail(42, "division by zero");
    a = truncateOperand(std::move(a), digits);
    b = truncateOperand(std::move(b), digits);
    Number q, r;
    if (a.isZero()) {
        *quotient = zero();
        *remainder = zero();
        return;
    }
    if (a.adjusted() < b.adjusted()) {
        *quotient = zero();
        *remainder = finish(a, digits);
        return;
    }
    if (a.adjusted() - b.adjusted() > digits)
        fail(26, "result of the integer division needs more than NUMERIC DIGITS digits");
    int64_t e = a.exponent - b.exponent;
    std::string num = a.coefficient, den = b.coefficient;
    if (e >= 0)
        num += std::string(static_cast<size_t>(e), '0');
    else
        den += std::string(static_cast<size_t>(-e), '0');
    std::string rem;
    q.coefficient = divideMagnitude(num, den, rem);
    if (static_cast<int64_t>(q.coefficient.size()) > digits)
        fail(26, "result of the integer division needs more than NUMERIC DIGITS digits");
    q.negative = a.negative != b.negative;
    r.coefficient = rem;
    r.exponent = std::min(a.exponent, b.exponent);
    r.negative = a.negative;
    *quotient = normalizedZero(q);
    r = finish(r, digits);
    while (r.exponent < 0 && r.coefficient.size() > 1 && r.coefficient.back() == '0') {
        r.coefficient.pop_back();
        ++r.exponent;
    }
    *remainder = r;
}

Number power(const Number& base, const Number& exponent, int digits) {
    std::optional<int64_t> n = wholeNumber(exponent, digits);
    if (!n)
        fail(26, "the power must be a whole number, found " +
                     formatNumber(exponent, {digits, 0, false}));
    if (*n > kMaxExponent || *n < -kMaxExponent) fail(26, "the power is too large");
    if (*n == 0) return fromInteger(1);
    if (base.isZero()) {
        if (*n < 0) fail(42, "division by zero");
        return zero();
    }
    uint64_t m = static_cast<uint64_t>(*n < 0 ? -*n : *n);
    // Every step at NUMERIC DIGITS, as Regina does, rather than ANSI's extra working digits.
    int work = digits;
    Number a = truncateOperand(base, digits);
    Number r = a;
    int top = 63;
    while (!((m >> top) & 1)) --top;
    for (int bit = top - 1; bit >= 0; --bit) {
        r = multiply(r, r, work);
        if ((m >> bit) & 1) r = multiply(r, a, work);
    }
    if (*n < 0) return divide(fromInteger(1), r, digits);
    r = finish(std::move(r), digits);
    // Only zeros after the decimal point are insignificant here.
    while (r.exponent < 0 && r.coefficient.size() > 1 && r.coefficient.back() == '0') {
        r.coefficient.pop_back();
        ++r.exponent;
    }
    return r;
}

} // namespace

std::optional<Number> parseNumber(std::string_view text) {
    size_t i = 0, n = text.size();
    while (i < n && isBlank(text[i])) ++i;
    Number r;
    if (i < n && (text[i] == '+' || text[i] == '-')) {
        r.negative = text[i] == '-';
        ++i;
        while (i < n && isBlank(text[i])) ++i;
    }
    std::string digits;
    digits.reserve(n - i);
    int64_t fraction = 0;
    bool anyDigit = false, point = false;
    for (; i < n; ++i) {
        char c = text[i];
        if (c >= '0' && c <= '9') {
            anyDigit = true;
            if (!(digits.empty() && c == '0')) digits.push_back(c);
            if (point) ++fraction;
        } else if (c == '.' && !point) {
            point = true;
        } else {
            break;
        }
    }
    if (!anyDigit) return std::nullopt;
    int64_t exp = 0;
    if (i < n && (text[i] == 'e' || text[i] == 'E')) {
        ++i;
        bool negExp = false;
        if (i < n && (text[i] == '+' || text[i] == '-')) {
            negExp = text[i] == '-';
            ++i;
        }
        if (i >= n || text[i] < '0' || text[i] > '9') return std::nullopt;
        for (; i < n && text[i] >= '0' && text[i] <= '9'; ++i) {
            // Saturate: such a number overflows in any arithmetic anyway.
            if (exp < 1000000000000LL) exp = exp * 10 + (text[i] - '0');
        }
        if (negExp) exp = -exp;
    }
    while (i < n && isBlank(text[i])) ++i;
    if (i != n) return std::nullopt;
    r.exponent = exp - fraction;
    if (digits.empty()) {
        r.coefficient = "0";
        r.negative = false;
    } else {
        r.coefficient = digits;
    }
    return r;
}

std::optional<int64_t> smallInteger(std::string_view text, int digits) {
    size_t i = 0;
    bool negative = false;
    if (!text.empty() && text[0] == '-') {
        negative = true;
        i = 1;
    }
    size_t n = text.size() - i;
    if (n == 0 || n > 18 || static_cast<int>(n) > digits) return std::nullopt;
    int64_t v = 0;
    for (; i < text.size(); ++i) {
        char c = text[i];
        if (c < '0' || c > '9') return std::nullopt;
        v = v * 10 + (c - '0');
    }
    return negative ? -v : v;
}

bool fitsDigits(int64_t value, int digits) {
    if (digits >= 18) return value > -1000000000000000000LL && value < 1000000000000000000LL;
    int64_t limit = 1;
    for (int i = 0; i < digits; ++i) limit *= 10;
    return value > -limit && value < limit;
}

Number fromInteger(int64_t value) {
    Number r;
    r.negative = value < 0;
    uint64_t m = value < 0 ? 0 - static_cast<uint64_t>(value) : static_cast<uint64_t>(value);
    r.coefficient = std::to_string(m);
    return r;
}

Number roundToDigits(Number n, int digits) {
    size_t d = static_cast<size_t>(digits);
    if (n.coefficient.size() <= d) return n;
    bool up = n.coefficient[d] >= '5';
    n.exponent += static_cast<int64_t>(n.coefficient.size() - d);
    n.coefficient.resize(d);
    if (up) {
        n.coefficient = addMagnitude(n.coefficient, "1");
        if (n.coefficient.size() > d) {
            n.coefficient.pop_back();
            ++n.exponent;
        }
    }
    stripLeadingZeros(n.coefficient);
    return n;
}

std::string formatNumber(const Number& value, const NumericSettings& settings) {
    Number n = roundToDigits(value, settings.digits);
    if (n.isZero()) return "0";
    std::string s = n.negative ? "-" : "";
    const std::string& c = n.coefficient;
    int64_t len = static_cast<int64_t>(c.size());
    int64_t adj = n.adjusted();
    if (n.exponent <= 0 && adj >= -6) {
        int64_t intLen = len + n.exponent;
        if (n.exponent == 0) {
            s += c;
        } else if (intLen > 0) {
            s += c.substr(0, static_cast<size_t>(intLen));
            s += '.';
            s += c.substr(static_cast<size_t>(intLen));
        } else {
            s += "0.";
            s += std::string(static_cast<size_t>(-intLen), '0');
            s += c;
        }
        return s;
    }
    if (n.exponent > 0 && adj < settings.digits) {
        s += c;
        s += std::string(static_cast<size_t>(n.exponent), '0');
        return s;
    }
    int64_t e = adj;
    int64_t intDigits = 1;
    if (settings.engineering) {
        int64_t mod = ((adj % 3) + 3) % 3;
        e = adj - mod;
        intDigits = mod + 1;
    }
    std::string m = c;
    if (static_cast<int64_t>(m.size()) < intDigits)
        m.append(static_cast<size_t>(intDigits) - m.size(), '0');
    s += m.substr(0, static_cast<size_t>(intDigits));
    if (static_cast<int64_t>(m.size()) > intDigits) {
        s += '.';
        s += m.substr(static_cast<size_t>(intDigits));
    }
    s += 'E';
    s += e < 0 ? '-' : '+';
    s += std::to_string(e < 0 ? -e : e);
    return s;
}

Number arithmetic(ArithOp op, const Number& a, const Number& b, int digits) {
    switch (op) {
    case ArithOp::Add:
        return add(a, b, digits);
    case ArithOp::Subtract: {
        Number nb = b;
        nb.negative = !nb.negative;
        return add(a, std::move(nb), digits);
    }
    case ArithOp::Multiply:
        return multiply(a, b, digits);
    case ArithOp::Divide:
        return divide(a, b, digits);
    case ArithOp::IntegerDivide:
    case ArithOp::Remainder: {
        Number q, r;
        divideInteger(a, b, digits, &q, &r);
        return op == ArithOp::IntegerDivide ? q : r;
    }
    case ArithOp::Power:
        return power(a, b, digits);
    }
    return zero();
}

// Both operands rounded to DIGITS-FUZZ digits, then compared exactly. This agrees with
// Regina at FUZZ 0, where ANSI's rounded subtraction would call 999999999 and 1E9 equal.
int compareNumbers(const Number& a, const Number& b, const NumericSettings& settings) {
    int digits = settings.digits - settings.fuzz;
    Number x = normalizedZero(roundToDigits(a, digits));
    Number y = normalizedZero(roundToDigits(b, digits));
    if (x.isZero() && y.isZero()) return 0;
    if (x.negative != y.negative || x.isZero() || y.isZero()) {
        if (x.isZero()) return y.negative ? 1 : -1;
        if (y.isZero()) return x.negative ? -1 : 1;
        return x.negative ? -1 : 1;
    }
    int magnitude;
    if (x.adjusted() != y.adjusted()) {
        magnitude = x.adjusted() < y.adjusted() ? -1 : 1;
    } else {
        // Same leading position: compare digit strings, the shorter padded with zeros.
        std::string cx = x.coefficient, cy = y.coefficient;
        size_t n = std::max(cx.size(), cy.size());
        cx.resize(n, '0');
        cy.resize(n, '0');
        int c = cx.compare(cy);
        magnitude = c < 0 ? -1 : (c > 0 ? 1 : 0);
    }
    return x.negative ? -magnitude : magnitude;
}

std::optional<int64_t> wholeNumber(const Number& value, int digits) {
    Number n = roundToDigits(value, digits);
    if (n.isZero()) return 0;
    std::string c = n.coefficient;
    if (n.exponent < 0) {
        size_t frac = static_cast<size_t>(-n.exponent);
        if (frac >= c.size()) return std::nullopt;
        for (size_t i = c.size() - frac; i < c.size(); ++i)
            if (c[i] != '0') return std::nullopt;
        c.resize(c.size() - frac);
    } else {
        if (n.exponent + static_cast<int64_t>(c.size()) > 18) return std::nullopt;
        c.append(static_cast<size_t>(n.exponent), '0');
    }
    if (c.size() > 18) return std::nullopt;
    int64_t v = std::stoll(c);
    return n.negative ? -v : v;
}

} // namespace rs::rexx
