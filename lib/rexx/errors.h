// rexx: REXX error numbers and texts (ANSI X3.274 numbering), and the exception the
// interpreter uses inside lib/rexx to carry an error to the clause that can trap it.
#pragma once

#include "base/source.h"

#include <string>
#include <string_view>

namespace rs::rexx {

// The standard text of REXX error `number`, or "" for a number REXX does not define.
std::string_view errorText(int number);

// A REXX error condition. Never leaves lib/rexx: run() turns it into a diagnostic.
struct RexxError {
    int number = 0;
    std::string detail; // what exactly was wrong, or ""
    SourceLocation where;
    // Set once the innermost activation has looked at its SIGNAL ON SYNTAX trap, so that
    // callers further out do not trap an error their callee already declined.
    bool trapChecked = false;

    // "REXX error 40: Incorrect call to routine: ABS argument 1 is not a number: 'x'"
    std::string message() const;
};

[[noreturn]] void fail(int number, std::string detail = {}, SourceLocation where = {});

} // namespace rs::rexx
