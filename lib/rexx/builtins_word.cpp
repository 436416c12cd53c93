// The word functions: a string as blank-delimited words.
#include "rexx/builtins.h"

#include <algorithm>

namespace rs::rexx::builtin {

namespace {

// Word by word, the words of `needle` at word `at` of `hay`.
bool wordsMatch(const std::string& hs, const std::vector<Word>& hay, size_t at,
                const std::string& ns, const std::vector<Word>& needle) {
    for (size_t j = 0; j < needle.size(); ++j)
        if (hay[at + j].length != needle[j].length ||
            hs.compare(hay[at + j].start, hay[at + j].length, ns, needle[j].start,
                       needle[j].length) != 0)
            return false;
    return true;
}

std::string delword(Call& c) {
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
}

// ARexx's FIND(haystack, phrase): WORDPOS with the strings the other way round.
std::string find(Call& c) {
    c.count(2, 2);
    auto hay = wordsOf(c.str(0)), needle = wordsOf(c.str(1));
    if (needle.empty()) return "0";
    for (size_t i = 0; i + needle.size() <= hay.size(); ++i)
        if (wordsMatch(c.str(0), hay, i, c.str(1), needle)) return std::to_string(i + 1);
    return "0";
}

std::string space(Call& c) {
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
}

std::string subword(Call& c) {
    c.count(2, 3);
    const std::string& s = c.str(0);
    size_t n = c.size(1, 1);
    auto w = wordsOf(s);
    if (n > w.size()) return {};
    size_t len = c.sizeOr(2, w.size(), 0);
    if (len == 0) return {};
    size_t last = std::min(w.size(), n - 1 + len) - 1;
    return s.substr(w[n - 1].start, w[last].start + w[last].length - w[n - 1].start);
}

std::string word(Call& c) {
    c.count(2, 2);
    const std::string& s = c.str(0);
    size_t n = c.size(1, 1);
    auto w = wordsOf(s);
    return n > w.size() ? std::string() : s.substr(w[n - 1].start, w[n - 1].length);
}

std::string wordindex(Call& c) {
    c.count(2, 2);
    size_t n = c.size(1, 1);
    auto w = wordsOf(c.str(0));
    return std::to_string(n > w.size() ? 0 : w[n - 1].start + 1);
}

std::string wordlength(Call& c) {
    c.count(2, 2);
    size_t n = c.size(1, 1);
    auto w = wordsOf(c.str(0));
    return std::to_string(n > w.size() ? 0 : w[n - 1].length);
}

std::string wordpos(Call& c) {
    c.count(2, 3);
    const std::string &ps = c.str(0), &hs = c.str(1);
    auto needle = wordsOf(ps), hay = wordsOf(hs);
    size_t start = c.sizeOr(2, 1, 1);
    if (needle.empty()) return "0";
    for (size_t i = start - 1; i + needle.size() <= hay.size(); ++i)
        if (wordsMatch(hs, hay, i, ps, needle)) return std::to_string(i + 1);
    return "0";
}

std::string words(Call& c) {
    c.count(1, 1);
    return std::to_string(wordsOf(c.str(0)).size());
}

} // namespace

void addWordFunctions(Table& table) {
    table.insert({
        {"DELWORD", delword},
        {"FIND", find},
        {"SPACE", space},
        {"SUBWORD", subword},
        {"WORD", word},
        {"WORDINDEX", wordindex},
        {"WORDLENGTH", wordlength},
        {"WORDPOS", wordpos},
        {"WORDS", words},
    });
}

} // namespace rs::rexx::builtin
