#include "rexx/rexx.h"

#include "rexx/errors.h"
#include "rexx/interpreter.h"
#include "rexx/lexer.h"
#include "rexx/program.h"

#include <new>

namespace rs::rexx {

bool run(const SourceFile& program, CommandHost& host, DiagnosticEngine& diags,
         const Options& options) {
    Program parsed;
    try {
        parsed = parseProgram(tokenize(&program, program.text()));
    } catch (const RexxError& e) {
        diags.error(e.where, e.message());
        return false;
    } catch (const std::bad_alloc&) {
        diags.error({}, RexxError{5, "out of memory while reading the program", {}}.message());
        return false;
    } catch (const std::exception& e) {
        diags.error({}, RexxError{49, e.what(), {}}.message());
        return false;
    }
    Interpreter interpreter(parsed, program, host, diags, options);
    return interpreter.run();
}

bool looksLikeRexx(std::string_view text) {
    size_t i = 0;
    while (i < text.size() && (text[i] == ' ' || text[i] == '\t' || text[i] == '\n' ||
                               text[i] == '\r' || text[i] == '\f' || text[i] == '\v'))
        ++i;
    return text.substr(i, 2) == "/*";
}

} // namespace rs::rexx
