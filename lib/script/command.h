// script: the command stream. A front end (plain command lines or a REXX program) turns a
// script into Commands, each one string as RayStorm's ARexx port received it, and sends them
// one at a time to a CommandHost (the scene builder, or a printer for `rsc --commands`).
#pragma once

#include "base/source.h"

#include <functional>
#include <string>

namespace rs {

struct Command {
    std::string text;
    // Where the command came from: the plain line, or the REXX clause that sent it.
    SourceLocation where;
    // True when column c of `text` is column where.column + c of the source line (plain
    // commands); then argument errors can point at the offending item itself.
    bool columnsExact = false;
};

// What RayStorm answers: RC (0 or a RayStorm error number) and, for GETERRORSTR, RESULT.
// `stop` tells the front end to stop running the script: the host has reported an error
// (or QUIT was received) and nothing the script does afterwards can change the outcome.
struct Reply {
    int rc = 0;
    std::string result;
    bool stop = false;
};

class CommandHost {
  public:
    virtual ~CommandHost() = default;
    virtual Reply send(const Command& command) = 0;
};

// Answers every command with RC 0 (GETERRORSTR with its message) and hands each command's
// text to `sink`; it executes nothing. This is `rsc --commands`.
class PrintingHost : public CommandHost {
  public:
    explicit PrintingHost(std::function<void(const Command&)> sink) : sink_(std::move(sink)) {}
    Reply send(const Command& command) override;

  private:
    std::function<void(const Command&)> sink_;
};

} // namespace rs
