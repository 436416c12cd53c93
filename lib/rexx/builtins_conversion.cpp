// The conversion functions between characters, hexadecimal, binary and decimal (B2X, C2D,
// D2X, ...), and the bit functions on strings (BITAND, and ARexx's BITSET, BITCOMP, ...).
#include "rexx/builtins.h"

#include <algorithm>

namespace rs::rexx::builtin {

namespace {

const char* const kHex = "0123456789ABCDEF";

std::string hexOf(std::string_view bytes) {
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

// Unsigned big integer (as a Number) from bytes.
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

// Argument 1 as binary or hexadecimal digits, or error 40.
std::string radixArgument(Call& c, bool binary) {
    auto d = radixDigits(c.str(0), binary);
    if (!d)
        c.bad(std::string("argument 1 is not a ") + (binary ? "binary" : "hexadecimal") +
              " string: " + quote(c.str(0)));
    return *d;
}

// D2C's and D2X's optional length, C2D's too.
std::optional<size_t> lengthArgument(Call& c, size_t i) {
    if (!c.has(i)) return std::nullopt;
    return c.size(i, 0);
}

std::string b2c(Call& c) {
    c.count(1, 1);
    return bytesOfHex(hexOfBinary(radixArgument(c, true)));
}

std::string b2x(Call& c) {
    c.count(1, 1);
    return hexOfBinary(radixArgument(c, true));
}

std::string c2b(Call& c) {
    c.count(1, 1);
    return binaryOfHex(hexOf(c.str(0)));
}

std::string c2d(Call& c) {
    c.count(1, 2);
    std::optional<size_t> len = lengthArgument(c, 1);
    return decimalOfBytes(c, c.str(0), len);
}

std::string c2x(Call& c) {
    c.count(1, 1);
    return hexOf(c.str(0));
}

std::string d2c(Call& c) {
    c.count(1, 2);
    std::optional<size_t> len = lengthArgument(c, 1);
    return bytesOfInteger(c, roundToDigits(c.num(0), c.in.numeric().digits), len);
}

std::string d2x(Call& c) {
    c.count(1, 2);
    std::optional<size_t> len = lengthArgument(c, 1);
    Number n = roundToDigits(c.num(0), c.in.numeric().digits);
    if (!len) {
        std::string hex = hexOf(bytesOfInteger(c, n, std::nullopt));
        size_t nz = hex.find_first_not_of('0');
        return nz == std::string::npos ? std::string("0") : hex.substr(nz);
    }
    std::string hex = hexOf(bytesOfInteger(c, n, (*len + 1) / 2));
    return hex.substr(hex.size() - *len);
}

std::string x2b(Call& c) {
    c.count(1, 1);
    return binaryOfHex(radixArgument(c, false));
}

std::string x2c(Call& c) {
    c.count(1, 1);
    return bytesOfHex(radixArgument(c, false));
}

std::string x2d(Call& c) {
    c.count(1, 2);
    std::string d = radixArgument(c, false);
    if (!c.has(1)) return decimalOfBytes(c, bytesOfHex(d), std::nullopt);
    size_t len = c.size(1, 0);
    if (len == 0) return "0";
    std::string hex = d;
    if (hex.size() > len) hex = hex.substr(hex.size() - len);
    bool negative = hexDigit(hex[0]) >= 8 && hex.size() == len;
    // Sign-extend to whole bytes so the two's complement arithmetic below applies.
    std::string ext = hex;
    if (ext.size() % 2) ext.insert(ext.begin(), negative ? 'F' : '0');
    if (hex.size() < len) ext.insert(0, std::string((len - hex.size()) % 2, '0'));
    std::string bytes = bytesOfHex(ext);
    return decimalOfBytes(c, bytes, negative ? std::optional<size_t>(bytes.size()) : std::nullopt);
}

enum class BitOp { And, Or, Xor };

// BITAND, BITOR, BITXOR: the shorter string is padded on the right only when a pad is given.
std::string bitwise(Call& c, BitOp op) {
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
        out[i] = static_cast<char>(op == BitOp::And  ? (x & y)
                                   : op == BitOp::Or ? (x | y)
                                                     : (x ^ y));
    }
    return out;
}

// bitand and bitor are C++'s alternative operator tokens, hence the camel case here.
std::string bitAnd(Call& c) {
    return bitwise(c, BitOp::And);
}
std::string bitOr(Call& c) {
    return bitwise(c, BitOp::Or);
}
std::string bitXor(Call& c) {
    return bitwise(c, BitOp::Xor);
}

enum class BitChange { Set, Clear, Flip, Test };

// ARexx's bit functions number bits from 0, the lowest bit of the last character.
std::string bitChange(Call& c, BitChange how) {
    c.count(2, 2);
    std::string s = c.str(0);
    size_t bit = c.size(1, 0);
    if (bit >= s.size() * 8) c.bad("bit " + c.str(1) + " is past the end of the string");
    size_t byte = s.size() - 1 - bit / 8;
    unsigned char mask = static_cast<unsigned char>(1u << (bit % 8));
    unsigned char v = static_cast<unsigned char>(s[byte]);
    if (how == BitChange::Test) return flag((v & mask) != 0);
    v = how == BitChange::Set ? (v | mask) : how == BitChange::Clear ? (v & ~mask) : (v ^ mask);
    s[byte] = static_cast<char>(v);
    return s;
}

std::string bitset(Call& c) {
    return bitChange(c, BitChange::Set);
}
std::string bitclr(Call& c) {
    return bitChange(c, BitChange::Clear);
}
std::string bitchg(Call& c) {
    return bitChange(c, BitChange::Flip);
}
std::string bittst(Call& c) {
    return bitChange(c, BitChange::Test);
}

std::string bitcomp(Call& c) {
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

} // namespace

void addConversionFunctions(Table& table) {
    table.insert({
        {"B2C", b2c},
        {"B2X", b2x},
        {"C2B", c2b},
        {"C2D", c2d},
        {"C2X", c2x},
        {"D2C", d2c},
        {"D2X", d2x},
        {"X2B", x2b},
        {"X2C", x2c},
        {"X2D", x2d},
        {"BITAND", bitAnd},
        {"BITOR", bitOr},
        {"BITXOR", bitXor},
        {"BITSET", bitset},
        {"BITCLR", bitclr},
        {"BITCHG", bitchg},
        {"BITTST", bittst},
        {"BITCOMP", bitcomp},
    });
}

} // namespace rs::rexx::builtin
