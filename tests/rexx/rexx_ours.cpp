// Runs a REXX program with rsc's interpreter and prints the oracle's line format; the
// diagnostics go to stderr. For comparing a program by hand: diff <(rexx_oracle ./x) <(rexx_ours
// x).
#include "base/files.h"
#include "harness.h"

#include <cstdio>
#include <iostream>

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: rexx_ours script\n");
        return 2;
    }
    auto text = rs::readFile(argv[1]);
    if (!text) {
        std::fprintf(stderr, "%s\n", text.error().message.c_str());
        return 2;
    }
    rs::rexx::test::Run r = rs::rexx::test::runOurs(argv[1], *text);
    for (const auto& d : r.diags.all())
        if (d.severity != rs::Severity::Note) std::cerr << rs::DiagnosticEngine::format(d);
    for (const auto& e : r.events) std::cout << e << '\n';
    return 0;
}
