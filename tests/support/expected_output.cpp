#include "expected_output.h"

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <gtest/gtest.h>
#include <sstream>
#include <vector>

namespace rs::test {

namespace {

struct Line {
    std::string_view text;
    bool newline = true; // false for a last line without its newline
    bool operator==(const Line&) const = default;
};

std::vector<Line> linesOf(std::string_view s) {
    std::vector<Line> lines;
    size_t start = 0;
    while (start < s.size()) {
        size_t end = s.find('\n', start);
        if (end == std::string_view::npos) {
            lines.push_back({s.substr(start), false});
            break;
        }
        lines.push_back({s.substr(start, end - start), true});
        start = end + 1;
    }
    return lines;
}

enum class Edit : char { Keep = ' ', Remove = '-', Add = '+' };

// The edits that turn a into b: common lines at both ends kept, the middle by longest common
// subsequence. A middle too large for the quadratic table is shown as removed, then added.
std::vector<Edit> editsBetween(const std::vector<Line>& a, const std::vector<Line>& b) {
    size_t prefix = 0;
    while (prefix < a.size() && prefix < b.size() && a[prefix] == b[prefix]) ++prefix;
    size_t suffix = 0;
    while (suffix < a.size() - prefix && suffix < b.size() - prefix &&
           a[a.size() - 1 - suffix] == b[b.size() - 1 - suffix])
        ++suffix;
    size_t n = a.size() - prefix - suffix, m = b.size() - prefix - suffix;
    std::vector<Edit> edits(prefix, Edit::Keep);
    if ((n + 1) * (m + 1) <= 4'000'000) {
        // common[i][j]: the longest common subsequence of a's and b's middles from i and j on.
        std::vector<uint32_t> common((n + 1) * (m + 1), 0);
        auto at = [&](size_t i, size_t j) -> uint32_t& { return common[i * (m + 1) + j]; };
        for (size_t i = n; i-- > 0;)
            for (size_t j = m; j-- > 0;)
                at(i, j) = a[prefix + i] == b[prefix + j] ? at(i + 1, j + 1) + 1
                                                          : std::max(at(i + 1, j), at(i, j + 1));
        size_t i = 0, j = 0;
        while (i < n || j < m) {
            if (i < n && j < m && a[prefix + i] == b[prefix + j]) {
                edits.push_back(Edit::Keep);
                ++i, ++j;
            } else if (j == m || (i < n && at(i + 1, j) >= at(i, j + 1))) {
                edits.push_back(Edit::Remove);
                ++i;
            } else {
                edits.push_back(Edit::Add);
                ++j;
            }
        }
    } else {
        edits.insert(edits.end(), n, Edit::Remove);
        edits.insert(edits.end(), m, Edit::Add);
    }
    edits.insert(edits.end(), suffix, Edit::Keep);
    return edits;
}

std::string hunkRange(size_t start, size_t count) {
    // As diff -u writes it: an empty range names the line before it.
    return std::to_string(count == 0 ? start : start + 1) + "," + std::to_string(count);
}

} // namespace

bool updatingExpectations() {
    const char* v = std::getenv("RS_UPDATE_EXPECTED");
    return v && std::string_view(v) == "1";
}

std::string unifiedDiff(std::string_view expected, std::string_view actual,
                        const std::string& expectedName, const std::string& actualName) {
    if (expected == actual) return {};
    const std::vector<Line> a = linesOf(expected), b = linesOf(actual);
    const std::vector<Edit> edits = editsBetween(a, b);
    constexpr size_t kContext = 3, kMaxLines = 400;
    std::ostringstream out;
    out << "--- " << expectedName << "\n+++ " << actualName << "\n";
    size_t written = 0, cut = 0;
    auto emit = [&](const std::string& line) {
        if (written < kMaxLines)
            out << line << "\n";
        else
            ++cut;
        ++written;
    };
    // posA and posB: the lines of a and b where edit k starts.
    std::vector<size_t> posA(edits.size() + 1), posB(edits.size() + 1);
    for (size_t k = 0; k < edits.size(); ++k) {
        posA[k + 1] = posA[k] + (edits[k] != Edit::Add);
        posB[k + 1] = posB[k] + (edits[k] != Edit::Remove);
    }
    size_t k = 0;
    while (k < edits.size()) {
        if (edits[k] == Edit::Keep) {
            ++k;
            continue;
        }
        // A hunk: from kContext lines before this change to kContext after the last change
        // that is at most 2 * kContext kept lines further on.
        size_t first = k >= kContext ? k - kContext : 0;
        size_t last = k;
        for (size_t j = k; j < edits.size(); ++j) {
            if (edits[j] != Edit::Keep)
                last = j;
            else if (j - last > 2 * kContext)
                break;
        }
        size_t end = std::min(edits.size(), last + 1 + kContext);
        emit("@@ -" + hunkRange(posA[first], posA[end] - posA[first]) + " +" +
             hunkRange(posB[first], posB[end] - posB[first]) + " @@");
        for (size_t j = first; j < end; ++j) {
            const Line& line = edits[j] == Edit::Add ? b[posB[j]] : a[posA[j]];
            emit(static_cast<char>(edits[j]) + std::string(line.text));
            if (!line.newline) emit("\\ No newline at end of file");
        }
        k = end;
    }
    if (cut) out << "... (" << cut << " more lines of diff not shown)\n";
    return out.str();
}

void expectMatchesFile(const std::filesystem::path& expected, const std::string& actual) {
    std::ifstream in(expected, std::ios::binary);
    std::ostringstream text;
    if (in) text << in.rdbuf();
    bool exists = static_cast<bool>(in);
    if (updatingExpectations()) {
        if (exists && text.str() == actual) return;
        std::error_code ec;
        std::filesystem::create_directories(expected.parent_path(), ec);
        std::ofstream out(expected, std::ios::binary);
        out << actual;
        if (!out) ADD_FAILURE() << "cannot write " << expected;
        return;
    }
    if (!exists) {
        ADD_FAILURE() << "no expected output " << expected
                      << " (tools/update-expected writes it from the current build); the "
                         "output is:\n"
                      << actual;
        return;
    }
    if (text.str() != actual)
        ADD_FAILURE() << "the output differs from " << expected
                      << " (tools/update-expected rewrites it, if the change is meant):\n"
                      << unifiedDiff(text.str(), actual, expected.string(), "actual");
}

} // namespace rs::test
