// rexx: executes a parsed program. Internal to lib/rexx; rexx.h is the public face. The clause
// loop, expressions, calls and conditions are interpreter.cpp; DO, END and SELECT control.cpp;
// the other instructions instructions.cpp; the built-in functions builtins*.cpp.
#pragma once

#include "base/diagnostics.h"
#include "rexx/number.h"
#include "rexx/program.h"
#include "rexx/rexx.h"
#include "rexx/variables.h"

#include <array>
#include <deque>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace rs::rexx {

enum class Condition { Error, Failure, Halt, NoValue, Syntax, NotReady };
inline constexpr size_t kConditionCount = 6;

struct Trap {
    bool enabled = false;
    bool viaCall = false; // CALL ON rather than SIGNAL ON
    bool delayed = false; // a CALL ON handler for it is running
    std::string label;
};

struct ConditionInfo {
    std::string name, description, instruction, state;
    bool present = false;
};

// One running routine: the main program, a CALLed routine or a function.
struct Activation {
    VariablePool* pool = nullptr;
    std::unique_ptr<VariablePool> ownPool; // after PROCEDURE
    std::vector<std::optional<std::string>> args;
    NumericSettings numeric;
    std::string address, previousAddress;
    std::array<Trap, kConditionCount> traps;
    ConditionInfo condition;
    std::string trace = "N";
    bool internal = false; // a CALLed routine or function, not the main program
    bool asFunction = false;
    bool procedureAllowed = false;      // PROCEDURE may come now (first clause after the label)
    VariablePool* callerPool = nullptr; // what PROCEDURE EXPOSE links to
};

using Args = std::vector<std::optional<std::string>>;

// An active DO or SELECT.
struct LoopFrame {
    size_t open = 0; // the DO or SELECT instruction
    bool select = false;
    bool matched = false; // SELECT: a WHEN was true, or OTHERWISE was reached
    bool loop = false;
    std::optional<Number> to;
    Number by = fromInteger(1);
    // TO and BY as plain integers, for the integer fast path of the loop.
    std::optional<int64_t> toInteger;
    std::optional<int64_t> byInteger = 1;
    std::optional<int64_t> remaining; // FOR, or the count of DO expr
};

// How a routine or an INTERPRET ended: by RETURN, with or without a value, or by running
// off its end.
struct Completion {
    bool returned = false;
    std::optional<std::string> value;
};

// One program text running in one activation: the next clause and the DOs and SELECTs it is
// inside. Each clause kind's executor reads it and moves `pc` on.
struct Execution {
    Execution(const Program& code, Activation& activation, bool isInterpreted, size_t start)
        : program(code), act(activation), interpreted(isInterpreted), pc(start) {}

    const Program& program;
    Activation& act;
    bool interpreted; // the code of an INTERPRET
    size_t pc;
    std::vector<LoopFrame> frames;
    Completion done;
    bool finished = false; // RETURN ended the routine
};

class Interpreter {
  public:
    Interpreter(const Program& program, const SourceFile& source, CommandHost& host,
                DiagnosticEngine& diags, const Options& options);
    bool run();

    // For the built-in functions.
    Activation& activation() { return *current_; }
    const NumericSettings& numeric() const { return current_->numeric; }
    const SourceFile& source() const { return source_; }
    std::string variableValue(const std::string& symbol, bool* exists);
    void assignSymbol(const std::string& symbol, const std::string& value);
    uint64_t nextRandom();
    void seedRandom(uint64_t seed);
    std::deque<std::string>& queue() { return queue_; }

  private:
    Completion execute(const Program& program, size_t pc, Activation& act, bool interpreted);
    void executeClause(Execution& ex);

    // One executor per kind of clause (control.cpp, instructions.cpp). Those given the
    // Execution choose the next clause themselves; after the others it is the one that follows.
    void doInstruction(Execution& ex, const Instruction& ins);
    void endInstruction(Execution& ex, const Instruction& ins);
    void whenInstruction(Execution& ex, const Instruction& ins);
    void otherwiseInstruction(Execution& ex, const Instruction& ins);
    void leaveOrIterate(Execution& ex, const Instruction& ins);
    void returnInstruction(Execution& ex, const Instruction& ins);
    void interpretInstruction(Execution& ex, const Instruction& ins);
    void trapInstruction(const Instruction& ins, Activation& act);
    void addressInstruction(const Instruction& ins, Activation& act);
    void callInstruction(const Instruction& ins, Activation& act);
    void dropInstruction(const Instruction& ins);
    void upperInstruction(const Instruction& ins);
    void optionsInstruction(const Instruction& ins, Activation& act);
    void numericInstruction(const Instruction& ins, Activation& act);
    void traceInstruction(const Instruction& ins, Activation& act);
    void procedureInstruction(const Instruction& ins, Activation& act);
    void parseInstruction(const Instruction& ins);

    // DO loops: the test at the top, the step at END, and LEAVE/ITERATE's search.
    bool loopContinues(Execution& ex, LoopFrame& f);
    void stepLoop(Execution& ex, size_t frameIndex);
    LoopFrame& activeSelect(Execution& ex, const Instruction& ins);

    std::string evaluate(const Expr& e);
    std::string evaluateBinary(const Expr& e);
    std::string evaluateFunction(const Expr& e);
    std::string tailOf(const Expr& e);
    std::string fetch(const Expr& e);
    void assign(const Expr& target, std::string value);
    void drop(const Expr& target);
    bool truth(const std::string& value, const SourceLocation& where);
    Number number(const std::string& value, const SourceLocation& where, const char* role);
    std::string formatted(const Number& n) { return formatNumber(n, current_->numeric); }

    std::optional<std::string> callRoutine(size_t label, Args args, const SourceLocation& where,
                                           bool asFunction);
    std::optional<std::string> invoke(const std::string& name, bool quoted, Args args,
                                      const SourceLocation& where, bool asFunction);
    void command(const std::string& env, const std::string& text, const SourceLocation& where);
    void raise(Condition c, const std::string& description, const SourceLocation& where);
    [[noreturn]] void jumpTo(const std::string& label, const SourceLocation& where);
    void parseTemplate(const std::vector<TemplateItem>& items, const std::string& source);
    void countClause(const SourceLocation& where);

    const Program& program_;
    const SourceFile& source_;
    CommandHost& host_;
    DiagnosticEngine& diags_;
    Options options_;
    Activation* current_ = nullptr;
    uint64_t clauses_ = 0;
    uint64_t random_ = 0;
    bool results_ = false;
    int64_t failAt_ = 0; // OPTIONS FAILAT: RC at or above this is a FAILURE (0: never)
    std::deque<std::string> queue_;
    unsigned depth_ = 0;
};

// REXX's blanks between words: space and tab.
inline bool isWhite(char c) {
    return c == ' ' || c == '\t';
}
std::string upperCase(std::string s);

// The built-in functions; nothing when `name` is not one.
std::optional<std::string> callBuiltin(Interpreter& in, const std::string& name, const Args& args,
                                       const SourceLocation& where);

// SHOW('P', name): the renderer's port names, RAYSTORM and RAYSTORM.n in any case.
bool isRayStormPort(std::string_view name);

} // namespace rs::rexx
