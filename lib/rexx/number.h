// rexx: REXX decimal arithmetic. Every REXX value is a string; arithmetic reads strings as
// decimal numbers, computes with NUMERIC DIGITS significant digits and writes the result back
// with REXX's formatting rules, so the text of every command comes out as REXX prints it.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace rs::rexx {

struct NumericSettings {
    int digits = 9;
    int fuzz = 0;
    bool engineering = false; // NUMERIC FORM ENGINEERING, else SCIENTIFIC
};

// The largest NUMERIC DIGITS we accept; arithmetic is quadratic in the number of digits.
inline constexpr int kMaxDigits = 1000;

// value = (negative ? -1 : 1) * coefficient * 10^exponent. The coefficient is a string of
// decimal digits without leading zeros ("0" for zero); trailing zeros are significant
// (1.50 is "150" with exponent -2).
struct Number {
    bool negative = false;
    std::string coefficient = "0";
    int64_t exponent = 0;

    bool isZero() const { return coefficient == "0"; }
    // Exponent of the most significant digit (0 for 1.5, 2 for 150, -1 for 0.15).
    int64_t adjusted() const { return exponent + static_cast<int64_t>(coefficient.size()) - 1; }
};

enum class ArithOp { Add, Subtract, Multiply, Divide, IntegerDivide, Remainder, Power };

// Reads REXX number syntax: blanks, optional sign, blanks, digits with an optional point,
// optional exponent, blanks. Nothing for any other string.
std::optional<Number> parseNumber(std::string_view text);

Number fromInteger(int64_t value);

// Rounds to `digits` significant digits, half away from zero.
Number roundToDigits(Number n, int digits);

// The REXX text of a number after rounding it to the settings' digits.
std::string formatNumber(const Number& n, const NumericSettings& settings);

// One arithmetic operation under `digits`. Throws RexxError 42 (overflow, division by
// zero) or 26 (a % result or power that is not a whole number).
Number arithmetic(ArithOp op, const Number& a, const Number& b, int digits);

// Numeric comparison under NUMERIC DIGITS less FUZZ: -1, 0 or 1.
int compareNumbers(const Number& a, const Number& b, const NumericSettings& settings);

// The fast path for the common case: `text` written as a plain integer (optional '-', then
// digits only) of at most `digits` and at most 18 digits. Integer arithmetic on such values
// gives exactly what the decimal engine gives, as long as the result has at most `digits`
// digits too (see fitsDigits).
std::optional<int64_t> smallInteger(std::string_view text, int digits);
bool fitsDigits(int64_t value, int digits);

// The value as an integer when it is a whole number at `digits` and fits in 18 digits.
std::optional<int64_t> wholeNumber(const Number& n, int digits);

} // namespace rs::rexx
