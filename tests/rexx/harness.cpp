#include "harness.h"

#include "script/command.h"

#include <memory>

namespace rs::rexx::test {

int rexxErrorNumber(const std::string& message) {
    const std::string prefix = "REXX error ";
    if (message.rfind(prefix, 0) != 0) return 0;
    return std::atoi(message.c_str() + prefix.size());
}

Run runOurs(const std::string& path, const std::string& text, const Options& options) {
    Run r;
    r.file = std::make_unique<SourceFile>(path, text);
    // Interleave commands with SAY notes and skip warnings in the order they happened: the
    // diagnostics seen so far are flushed whenever a command arrives.
    size_t seen = 0;
    auto flush = [&] {
        const auto& all = r.diags.all();
        for (; seen < all.size(); ++seen) {
            const Diagnostic& d = all[seen];
            if (d.severity == Severity::Note) r.events.push_back("SAY " + d.message);
            const std::string skip = "command for ADDRESS ";
            if (d.severity == Severity::Warning && d.message.rfind(skip, 0) == 0) {
                std::string rest = d.message.substr(skip.size());
                size_t env = rest.find(' ');
                size_t colon = rest.find("): ");
                if (env != std::string::npos && colon != std::string::npos)
                    r.events.push_back("SKIP " + rest.substr(0, env) + " " +
                                       rest.substr(colon + 3));
            }
        }
    };
    PrintingHost host([&](const Command& c) {
        flush();
        r.events.push_back("CMD " + c.text);
    });
    r.ok = run(*r.file, host, r.diags, options);
    flush();
    int number = 0;
    for (const Diagnostic& d : r.diags.all())
        if (d.severity == Severity::Error) {
            number = rexxErrorNumber(d.message);
            break;
        }
    r.events.push_back("END " + std::to_string(r.ok ? 0 : number));
    return r;
}

} // namespace rs::rexx::test
