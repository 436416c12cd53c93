// rsc: compiles a RayStorm scene script into a scene file.
#include "base/diagnostics.h"
#include "base/files.h"
#include "compiler/compiler.h"
#include "script/command.h"

#include <CLI/CLI.hpp>
#include <iostream>

namespace {

std::string defaultOutput(const std::string& input) {
    size_t slash = input.find_last_of('/');
    std::string base = slash == std::string::npos ? input : input.substr(slash + 1);
    size_t dot = base.find_last_of('.');
    if (dot != std::string::npos && dot > 0) base.resize(dot);
    return base + ".rsb";
}

} // namespace

int main(int argc, char** argv) {
    CLI::App app{"rsc: compile a RayStorm scene script (.ray) into a scene file (.rsb)"};
    app.set_version_flag("--version", std::string("rsc ") + RS_VERSION_STRING);
    std::string input, output, dialect = "auto", depfile;
    bool commands = false, quiet = false;
    app.add_option("script", input, "The scene script to compile")->required();
    app.add_option(
        "-o,--output", output,
        "The scene file to write (default: the script's name with .rsb, in the current directory)");
    app.add_option("--dialect", dialect,
                   "How to read the script: auto (REXX if it starts with /*), rexx, plain")
        ->check(CLI::IsMember({"auto", "rexx", "plain"}));
    app.add_flag(
        "--commands", commands,
        "Print the command stream the script sends, one command per line, and write no scene file");
    app.add_flag("-q,--quiet", quiet, "Print errors only (no warnings or notes)");
    app.add_option("--depfile", depfile,
                   "Also write a make rule listing every file the compile read (the script, "
                   "includes, objects, pictures), like gcc -MD");
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        int code = app.exit(e);
        return e.get_exit_code() == 0 ? code : 2;
    }

    rs::CompileOptions options;
    options.dialect = dialect == "rexx"    ? rs::Dialect::Rexx
                      : dialect == "plain" ? rs::Dialect::Plain
                                           : rs::Dialect::Auto;
    rs::DiagnosticEngine diags(&std::cerr);
    diags.setQuiet(quiet);
    rs::SourceManager sources;

    if (commands) {
        auto file = sources.load(input);
        if (!file) {
            std::cerr << "rsc: error: " << file.error().message << '\n';
            return 1;
        }
        rs::PrintingHost printer([](const rs::Command& c) { std::cout << c.text << '\n'; });
        bool ok = rs::runScript(**file, printer, diags, sources, options);
        std::cout.flush();
        return ok ? 0 : 1;
    }

    auto program = rs::compileFile(sources, input, diags, options);
    if (!program) {
        std::cerr << "rsc: " << diags.errorCount()
                  << (diags.errorCount() == 1 ? " error" : " errors")
                  << "; no scene file written\n";
        return 1;
    }
    if (output.empty()) output = defaultOutput(input);
    std::vector<uint8_t> bytes = rs::serialize(*program);
    auto written = rs::writeFileAtomically(
        output, {reinterpret_cast<const char*>(bytes.data()), bytes.size()});
    if (!written) {
        std::cerr << "rsc: error: " << written.error().message << '\n';
        return 1;
    }
    if (!depfile.empty()) {
        auto deps = rs::writeFileAtomically(
            depfile, rs::makeDependencies(output, input, program->dependencies));
        if (!deps) {
            std::cerr << "rsc: error: " << deps.error().message << '\n';
            return 1;
        }
    }
    return 0;
}
