// The functions of ARexx's rexxmathlib.library (SIN, SQRT, POW, ...): computed in binary
// floating point, then given at most NUMERIC DIGITS (and never more than 16) significant
// digits, without trailing zeros.
#include "rexx/builtins.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace rs::rexx::builtin {

namespace {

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

// A function of one argument defined on [lo, hi] (or (lo, hi] with openLow).
std::string unary(Call& c, double (*f)(double), double lo, double hi, bool openLow = false) {
    c.count(1, 1);
    double x = mathArg(c, 0);
    if (x < lo || x > hi || (openLow && x == lo))
        c.bad("argument " + c.str(0) + " is outside the function's domain");
    return mathResult(c, f(x));
}

std::string sin(Call& c) {
    return unary(
        c, [](double x) { return std::sin(x); }, -1e15, 1e15);
}

std::string cos(Call& c) {
    return unary(
        c, [](double x) { return std::cos(x); }, -1e15, 1e15);
}

std::string tan(Call& c) {
    return unary(
        c, [](double x) { return std::tan(x); }, -1e15, 1e15);
}

std::string asin(Call& c) {
    return unary(
        c, [](double x) { return std::asin(x); }, -1, 1);
}

std::string acos(Call& c) {
    return unary(
        c, [](double x) { return std::acos(x); }, -1, 1);
}

std::string atan(Call& c) {
    return unary(
        c, [](double x) { return std::atan(x); }, -HUGE_VAL, HUGE_VAL);
}

std::string sqrt(Call& c) {
    return unary(
        c, [](double x) { return std::sqrt(x); }, 0, HUGE_VAL);
}

std::string exp(Call& c) {
    return unary(
        c, [](double x) { return std::exp(x); }, -HUGE_VAL, 700);
}

std::string log(Call& c) {
    return unary(
        c, [](double x) { return std::log(x); }, 0, HUGE_VAL, true);
}

std::string log10(Call& c) {
    return unary(
        c, [](double x) { return std::log10(x); }, 0, HUGE_VAL, true);
}

std::string pow(Call& c) {
    c.count(2, 2);
    double x = mathArg(c, 0), y = mathArg(c, 1);
    if (x < 0 && std::floor(y) != y)
        c.bad("cannot raise the negative " + c.str(0) + " to the fractional power " + c.str(1));
    if (x == 0 && y < 0) c.bad("cannot raise 0 to a negative power");
    return mathResult(c, std::pow(x, y));
}

} // namespace

void addMathFunctions(Table& table) {
    table.insert({
        {"SIN", sin},
        {"COS", cos},
        {"TAN", tan},
        {"ASIN", asin},
        {"ACOS", acos},
        {"ATAN", atan},
        {"SQRT", sqrt},
        {"EXP", exp},
        {"LOG", log},
        {"LOG10", log10},
        {"POW", pow},
    });
}

} // namespace rs::rexx::builtin
