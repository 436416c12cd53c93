// The string functions: pieces, padding, searching, comparing and classifying strings.
#include "rexx/builtins.h"
#include "rexx/lexer.h"

#include <algorithm>

namespace rs::rexx::builtin {

namespace {

std::string abbrev(Call& c) {
    c.count(2, 3);
    const std::string& info = c.str(0);
    const std::string& ab = c.str(1);
    size_t min = c.sizeOr(2, ab.size(), 0);
    return flag(ab.size() >= min && info.compare(0, ab.size(), ab) == 0 &&
                ab.size() <= info.size());
}

std::string center(Call& c) {
    c.count(2, 3);
    const std::string& s = c.str(0);
    size_t len = c.size(1, 0);
    char pad = c.pad(2);
    if (len >= s.size()) {
        size_t left = (len - s.size()) / 2;
        return std::string(left, pad) + s + std::string(len - s.size() - left, pad);
    }
    return s.substr((s.size() - len) / 2, len);
}

std::string changestr(Call& c) {
    c.count(3, 3);
    const std::string &needle = c.str(0), &hay = c.str(1), &repl = c.str(2);
    if (needle.empty()) return hay;
    std::string out;
    size_t i = 0;
    for (size_t p; (p = hay.find(needle, i)) != std::string::npos; i = p + needle.size())
        out += hay.substr(i, p - i) + repl;
    return out + hay.substr(i);
}

std::string compare(Call& c) {
    c.count(2, 3);
    const std::string &a = c.str(0), &b = c.str(1);
    char pad = c.pad(2);
    size_t n = std::max(a.size(), b.size());
    for (size_t i = 0; i < n; ++i) {
        char x = i < a.size() ? a[i] : pad, y = i < b.size() ? b[i] : pad;
        if (x != y) return std::to_string(i + 1);
    }
    return "0";
}

std::string compress(Call& c) {
    c.count(1, 2);
    std::string s = c.str(0);
    std::string list = c.strOr(1, " ");
    s.erase(std::remove_if(s.begin(), s.end(),
                           [&](char ch) { return list.find(ch) != std::string::npos; }),
            s.end());
    return s;
}

std::string copies(Call& c) {
    c.count(2, 2);
    const std::string& s = c.str(0);
    size_t n = c.size(1, 0);
    if (s.size() * n > 100'000'000) c.bad("result would be longer than 100000000 characters");
    std::string out;
    out.reserve(s.size() * n);
    for (size_t i = 0; i < n; ++i) out += s;
    return out;
}

std::string countstr(Call& c) {
    c.count(2, 2);
    const std::string &needle = c.str(0), &hay = c.str(1);
    if (needle.empty()) return "0";
    size_t n = 0;
    for (size_t p = hay.find(needle); p != std::string::npos;
         p = hay.find(needle, p + needle.size()))
        ++n;
    return std::to_string(n);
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

std::string delstr(Call& c) {
    c.count(2, 3);
    std::string s = c.str(0);
    size_t n = c.size(1, 1);
    if (n > s.size()) return s;
    size_t len = c.sizeOr(2, s.size(), 0);
    return s.erase(n - 1, len);
}

// ARexx: the sum of the characters' codes, modulo 256.
std::string hash(Call& c) {
    c.count(1, 1);
    unsigned sum = 0;
    for (unsigned char ch : c.str(0)) sum += ch;
    return std::to_string(sum % 256);
}

// ARexx's INDEX(haystack, needle, start): POS with the strings the other way round.
std::string index(Call& c) {
    c.count(2, 3);
    size_t start = c.sizeOr(2, 1, 1);
    const std::string &hay = c.str(0), &needle = c.str(1);
    if (needle.empty() || start > hay.size()) return "0";
    size_t p = hay.find(needle, start - 1);
    return std::to_string(p == std::string::npos ? 0 : p + 1);
}

std::string insert(Call& c) {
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
}

std::string lastpos(Call& c) {
    c.count(2, 3);
    const std::string &needle = c.str(0), &hay = c.str(1);
    size_t start = c.sizeOr(2, hay.size(), 1);
    if (needle.empty() || needle.size() > hay.size()) return "0";
    size_t from = std::min(start, hay.size());
    if (from < needle.size()) return "0";
    size_t p = hay.rfind(needle, from - needle.size());
    return std::to_string(p == std::string::npos ? 0 : p + 1);
}

std::string left(Call& c) {
    c.count(2, 3);
    const std::string& s = c.str(0);
    size_t len = c.size(1, 0);
    char pad = c.pad(2);
    if (len <= s.size()) return s.substr(0, len);
    return s + std::string(len - s.size(), pad);
}

std::string length(Call& c) {
    c.count(1, 1);
    return std::to_string(c.str(0).size());
}

std::string overlay(Call& c) {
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
}

std::string pos(Call& c) {
    c.count(2, 3);
    const std::string &needle = c.str(0), &hay = c.str(1);
    size_t start = c.sizeOr(2, 1, 1);
    if (needle.empty() || start > hay.size()) return "0";
    size_t p = hay.find(needle, start - 1);
    return std::to_string(p == std::string::npos ? 0 : p + 1);
}

std::string reverse(Call& c) {
    c.count(1, 1);
    std::string s = c.str(0);
    std::reverse(s.begin(), s.end());
    return s;
}

std::string right(Call& c) {
    c.count(2, 3);
    const std::string& s = c.str(0);
    size_t len = c.size(1, 0);
    char pad = c.pad(2);
    if (len <= s.size()) return s.substr(s.size() - len);
    return std::string(len - s.size(), pad) + s;
}

std::string strip(Call& c) {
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
}

std::string substr(Call& c) {
    c.count(2, 4);
    const std::string& s = c.str(0);
    size_t n = c.size(1, 1);
    char pad = c.pad(3);
    size_t len = c.has(2) ? c.size(2, 0) : (n - 1 < s.size() ? s.size() - (n - 1) : 0);
    std::string out = n - 1 < s.size() ? s.substr(n - 1, len) : std::string();
    out.append(len - out.size(), pad);
    return out;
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

// ARexx: trailing blanks removed.
std::string trim(Call& c) {
    c.count(1, 1);
    std::string s = c.str(0);
    while (!s.empty() && isWhite(s.back())) s.pop_back();
    return s;
}

std::string upper(Call& c) {
    c.count(1, 1);
    return upperCase(c.str(0));
}

std::string verify(Call& c) {
    c.count(2, 4);
    const std::string &s = c.str(0), &ref = c.str(1);
    char o = c.option(2, "NM", 'N');
    size_t start = c.sizeOr(3, 1, 1);
    for (size_t i = start - 1; i < s.size(); ++i) {
        bool in = ref.find(s[i]) != std::string::npos;
        if ((o == 'N') != in) return std::to_string(i + 1);
    }
    return "0";
}

std::string xrange(Call& c) {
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
}

} // namespace

void addStringFunctions(Table& table) {
    table.insert({
        {"ABBREV", abbrev},       {"CENTER", center},       {"CENTRE", center},
        {"CHANGESTR", changestr}, {"COMPARE", compare},     {"COMPRESS", compress},
        {"COPIES", copies},       {"COUNTSTR", countstr},   {"DATATYPE", datatype},
        {"DELSTR", delstr},       {"HASH", hash},           {"INDEX", index},
        {"INSERT", insert},       {"LASTPOS", lastpos},     {"LEFT", left},
        {"LENGTH", length},       {"OVERLAY", overlay},     {"POS", pos},
        {"REVERSE", reverse},     {"RIGHT", right},         {"STRIP", strip},
        {"SUBSTR", substr},       {"TRANSLATE", translate}, {"TRIM", trim},
        {"UPPER", upper},         {"VERIFY", verify},       {"XRANGE", xrange},
    });
}

} // namespace rs::rexx::builtin
