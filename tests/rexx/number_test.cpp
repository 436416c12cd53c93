// The decimal arithmetic engine against known REXX results (TRL2/ANSI examples and Regina).
#include "rexx/errors.h"
#include "rexx/number.h"

#include <gtest/gtest.h>

using namespace rs::rexx;

namespace {

std::string calc(const std::string& a, ArithOp op, const std::string& b, int digits = 9,
                 bool engineering = false) {
    auto x = parseNumber(a);
    auto y = parseNumber(b);
    EXPECT_TRUE(x && y) << a << " " << b;
    NumericSettings s{digits, 0, engineering};
    return formatNumber(arithmetic(op, *x, *y, digits), s);
}

std::string add(const std::string& a, const std::string& b, int d = 9) {
    return calc(a, ArithOp::Add, b, d);
}
std::string sub(const std::string& a, const std::string& b, int d = 9) {
    return calc(a, ArithOp::Subtract, b, d);
}
std::string mul(const std::string& a, const std::string& b, int d = 9) {
    return calc(a, ArithOp::Multiply, b, d);
}
std::string div(const std::string& a, const std::string& b, int d = 9) {
    return calc(a, ArithOp::Divide, b, d);
}
std::string idiv(const std::string& a, const std::string& b, int d = 9) {
    return calc(a, ArithOp::IntegerDivide, b, d);
}
std::string rem(const std::string& a, const std::string& b, int d = 9) {
    return calc(a, ArithOp::Remainder, b, d);
}
std::string pow(const std::string& a, const std::string& b, int d = 9) {
    return calc(a, ArithOp::Power, b, d);
}

int errorOf(const std::string& a, ArithOp op, const std::string& b, int digits = 9) {
    try {
        calc(a, op, b, digits);
    } catch (const RexxError& e) {
        return e.number;
    }
    return 0;
}

int cmp(const std::string& a, const std::string& b, int digits = 9, int fuzz = 0) {
    return compareNumbers(*parseNumber(a), *parseNumber(b), {digits, fuzz, false});
}

} // namespace

TEST(RexxNumber, ParsesRexxNumberSyntax) {
    EXPECT_TRUE(parseNumber("12"));
    EXPECT_TRUE(parseNumber(" + 0.003 "));
    EXPECT_TRUE(parseNumber("17."));
    EXPECT_TRUE(parseNumber(".5"));
    EXPECT_TRUE(parseNumber("4E9"));
    EXPECT_TRUE(parseNumber("0.73e-7"));
    EXPECT_TRUE(parseNumber("\t-1\t"));
    EXPECT_FALSE(parseNumber("."));
    EXPECT_FALSE(parseNumber(""));
    EXPECT_FALSE(parseNumber("1e"));
    EXPECT_FALSE(parseNumber("1e+"));
    EXPECT_FALSE(parseNumber("1 2"));
    EXPECT_FALSE(parseNumber("--1"));
    EXPECT_FALSE(parseNumber("1.2.3"));
    EXPECT_FALSE(parseNumber("0x10"));
    EXPECT_FALSE(parseNumber("1 e3"));
}

TEST(RexxNumber, AdditionKeepsTrailingZeros) {
    EXPECT_EQ(add("2.40", "2"), "4.40");
    EXPECT_EQ(sub("2.40", "2"), "0.40");
    EXPECT_EQ(add("1.50", "1"), "2.50");
    EXPECT_EQ(sub("1.50", "1.50"), "0");
    EXPECT_EQ(add("10", "-0.2"), "9.8");
    EXPECT_EQ(add("0", "1.50"), "1.50");
    EXPECT_EQ(add("0.000", "1"), "1");
    EXPECT_EQ(add("-0", "0"), "0");
    EXPECT_EQ(add("  12  ", "0"), "12");
}

TEST(RexxNumber, AdditionRoundsFromTheLargerOperand) {
    EXPECT_EQ(sub("0.110399996", "0.0574666667"), "0.052933329");
    EXPECT_EQ(add("1.67759990", "-0.809066675"), "0.86853323");
    EXPECT_EQ(sub("1", "0.9999999999"), "0");
    EXPECT_EQ(sub("1", "0.00000000049"), "1.00000000");
    EXPECT_EQ(add("999999999", "1"), "1.00000000E+9");
    EXPECT_EQ(add("99999", "0.6", 5), "1.0000E+5");
    EXPECT_EQ(add("100", "0.001", 5), "100.00");
    EXPECT_EQ(sub("123.456", "123.4549", 5), "0");
    EXPECT_EQ(add("9.99E7", "-502", 5), "9.9900E+7");
    EXPECT_EQ(sub("1.5", "0.0500001", 2), "1.5");
    EXPECT_EQ(add("1E+100", "1"), "1.00000000E+100");
    EXPECT_EQ(add("1", "1E-100"), "1.00000000");
}

TEST(RexxNumber, Multiplication) {
    EXPECT_EQ(mul("2.40", "2"), "4.80");
    EXPECT_EQ(mul("1.5", "2"), "3.0");
    EXPECT_EQ(mul("1e6", "1e6"), "1E+12");
    EXPECT_EQ(mul("1E9", "10"), "1.0E+10");
    EXPECT_EQ(mul("0.00", "5"), "0");
    EXPECT_EQ(mul(".2", "-1"), "-0.2");
    EXPECT_EQ(mul("1234567890", "1"), "1.23456789E+9");
    // Operands are cut to DIGITS+1 digits before use.
    EXPECT_EQ(mul("1.0049", "100", 3), "100");
    EXPECT_EQ(mul("123456789", "2.0000000005"), "246913578");
    EXPECT_EQ(mul("1.01", "1.449", 3), "1.46");
}

TEST(RexxNumber, Division) {
    EXPECT_EQ(div("1", "3"), "0.333333333");
    EXPECT_EQ(div("2", "3"), "0.666666667");
    EXPECT_EQ(div("2.40", "2"), "1.2");
    EXPECT_EQ(div("12", "4"), "3");
    EXPECT_EQ(div("10", "4"), "2.5");
    EXPECT_EQ(div("1", "3E10"), "3.33333333E-11");
    EXPECT_EQ(div("1e10", "1"), "1E+10");
    EXPECT_EQ(div("100", "1"), "100");
    EXPECT_EQ(div("1910", "1E-6"), "1.910E+9");
    EXPECT_EQ(div("9.99E9", "123E-7", 5), "8.1220E+14");
    EXPECT_EQ(div("7E-2", "9.99E4", 5), "7.007E-7");
    EXPECT_EQ(div("-10", "9.99"), "-1.001001");
    EXPECT_EQ(div("1.724", "30"), "0.0574666667");
    EXPECT_EQ(errorOf("1", ArithOp::Divide, "0"), 42);
}

TEST(RexxNumber, IntegerDivisionAndRemainder) {
    EXPECT_EQ(idiv("7", "2"), "3");
    EXPECT_EQ(idiv("-7", "2"), "-3");
    EXPECT_EQ(rem("-7", "2"), "-1");
    EXPECT_EQ(rem("7", "-2"), "1");
    EXPECT_EQ(rem("7.5", "2"), "1.5");
    EXPECT_EQ(idiv("-7.5", "2"), "-3");
    EXPECT_EQ(idiv("5", "0.3", 3), "16");
    EXPECT_EQ(rem("5", "0.3", 3), "0.2");
    EXPECT_EQ(rem("7.50", "2", 3), "1.5");
    EXPECT_EQ(rem("49881", "2.5", 5), "1");
    EXPECT_EQ(idiv("41207", "0.7", 5), "58867");
    EXPECT_EQ(idiv("0.5", "3"), "0");
    EXPECT_EQ(rem("0.5", "3"), "0.5");
    EXPECT_EQ(errorOf("1000", ArithOp::IntegerDivide, "0.3", 3), 26);
    EXPECT_EQ(errorOf("1", ArithOp::Remainder, "0"), 42);
}

TEST(RexxNumber, Power) {
    EXPECT_EQ(pow("2", "10"), "1024");
    EXPECT_EQ(pow("2", "0"), "1");
    EXPECT_EQ(pow("0", "0"), "1");
    EXPECT_EQ(pow("2", "-2"), "0.25");
    EXPECT_EQ(pow("3", "-1"), "0.333333333");
    EXPECT_EQ(pow("10", "20"), "1.00000000E+20");
    EXPECT_EQ(pow("1.0", "2"), "1");
    EXPECT_EQ(pow("1.50", "1"), "1.5");
    EXPECT_EQ(pow("-2", "3"), "-8");
    EXPECT_EQ(pow("1E-12", "-2"), "1E+24");
    EXPECT_EQ(pow("7", "-3"), "0.0029154519");
    EXPECT_EQ(pow("2", "100"), "1.26765061E+30");
    EXPECT_EQ(errorOf("2", ArithOp::Power, "0.5"), 26);
    EXPECT_EQ(errorOf("0", ArithOp::Power, "-1"), 42);
}

TEST(RexxNumber, ExponentialNotation) {
    NumericSettings sci{9, 0, false}, eng{9, 0, true};
    auto f = [](const char* s, const NumericSettings& ns) {
        return formatNumber(*parseNumber(s), ns);
    };
    EXPECT_EQ(f("0.000001", sci), "0.000001");
    EXPECT_EQ(f("0.0000001", sci), "1E-7");
    EXPECT_EQ(f("0.0000012345", sci), "0.0000012345");
    EXPECT_EQ(f("123456789", sci), "123456789");
    EXPECT_EQ(f("1234567890", sci), "1.23456789E+9");
    EXPECT_EQ(f("1E10", eng), "10E+9");
    EXPECT_EQ(f("1.5E11", eng), "150E+9");
    EXPECT_EQ(f("12E-9", eng), "12E-9");
    EXPECT_EQ(f("1E-7", eng), "100E-9");
    EXPECT_EQ(f("-1.5E-11", sci), "-1.5E-11");
    EXPECT_EQ(f("12345678901234567890", {20, 0, false}), "12345678901234567890");
    EXPECT_EQ(calc("1e999999999", ArithOp::Multiply, "1"), "1E+999999999");
    EXPECT_EQ(errorOf("1e999999999", ArithOp::Multiply, "10"), 42);
    EXPECT_EQ(errorOf("1e-999999999", ArithOp::Multiply, "0.1"), 42);
}

TEST(RexxNumber, DigitsSetting) {
    EXPECT_EQ(div("1", "3", 5), "0.33333");
    EXPECT_EQ(add("123456", "0", 5), "1.2346E+5");
    EXPECT_EQ(div("1", "3", 20), "0.33333333333333333333");
    EXPECT_EQ(pow("2", "64", 20), "18446744073709551616");
    EXPECT_EQ(add("0.00001234567", "0", 5), "0.000012346");
    EXPECT_EQ(mul("99.949", "1", 3), "99.9");
    EXPECT_EQ(add("9999", "0", 3), "1.00E+4");
}

TEST(RexxNumber, Comparison) {
    EXPECT_EQ(cmp("1e-7", "0.0000001"), 0);
    EXPECT_EQ(cmp("100", "1E2"), 0);
    EXPECT_EQ(cmp("999999999", "1000000000"), -1);
    EXPECT_EQ(cmp("-1", "1"), -1);
    EXPECT_EQ(cmp("-2", "-1"), -1);
    EXPECT_EQ(cmp("0", "-0.0"), 0);
    EXPECT_EQ(cmp("1.001", "1", 3), 0);
    EXPECT_EQ(cmp("1.01", "1", 3), 1);
    EXPECT_EQ(cmp("1.00000001", "1.00000000", 9, 1), 0);
    EXPECT_EQ(cmp("1.0000001", "1.00000000", 9, 1), 1);
}

TEST(RexxNumber, WholeNumbers) {
    EXPECT_EQ(wholeNumber(*parseNumber("4.0"), 9), 4);
    EXPECT_EQ(wholeNumber(*parseNumber("-12"), 9), -12);
    EXPECT_EQ(wholeNumber(*parseNumber("1E3"), 9), 1000);
    EXPECT_FALSE(wholeNumber(*parseNumber("4.5"), 9));
    EXPECT_FALSE(wholeNumber(*parseNumber("1E30"), 40));
    // Rounded to DIGITS first, as REXX does.
    EXPECT_EQ(wholeNumber(*parseNumber("4.00000000001"), 9), 4);
}
