// rexx: a parsed REXX program. Instructions are kept as one flat list per program text, in
// source order, with the structure (DO/END, IF/ELSE, SELECT/WHEN) resolved to indices, because
// SIGNAL and CALL may enter the list at any label.
#pragma once

#include "base/source.h"
#include "rexx/lexer.h"

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

namespace rs::rexx {

enum class ExprKind { Literal, Variable, Stem, Compound, Function, Unary, Binary };

enum class BinaryOp {
    Add,
    Subtract,
    Multiply,
    Divide,
    IntegerDivide,
    Remainder,
    Power,
    Concat,
    BlankConcat,
    Equal,
    NotEqual,
    Greater,
    Less,
    GreaterEqual,
    LessEqual,
    StrictEqual,
    StrictNotEqual,
    StrictGreater,
    StrictLess,
    StrictGreaterEqual,
    StrictLessEqual,
    And,
    Or,
    Xor
};

enum class UnaryOp { Not, Minus, Plus };

struct Expr;
using ExprPtr = std::unique_ptr<Expr>;

// One part of a compound symbol's tail: a constant, or a simple symbol to substitute.
struct TailPart {
    std::string text;
    bool variable = false;
};

struct Expr {
    ExprKind kind = ExprKind::Literal;
    SourceLocation where;
    // Literal: its value. Variable: its name. Stem and Compound: the stem ("A."). Function:
    // the name as written (upper case unless it was a string).
    std::string text;
    BinaryOp binary = BinaryOp::Concat;
    UnaryOp unary = UnaryOp::Not;
    std::vector<ExprPtr> operands; // Function arguments: null for an omitted argument
    std::vector<TailPart> tail;
    bool quotedName = false; // a function named by a string skips internal labels
};

enum class TemplateKind {
    Target,     // a variable, or `.` when target is null
    Literal,    // 'abc'
    VarPattern, // (name)
    Absolute,   // =5, 5, =(name)
    Relative,   // +5, -5, +(name), -(name)
};

struct TemplateItem {
    TemplateKind kind = TemplateKind::Target;
    ExprPtr target;   // Target: the variable; VarPattern and positions with (name): the name
    std::string text; // Literal pattern
    int64_t position = 0;
    bool negative = false;
    SourceLocation where;
};

// PARSE templates, one per comma-separated argument.
using Template = std::vector<std::vector<TemplateItem>>;

enum class Op {
    Nop,
    Label,
    Assign,
    Command,
    Say,
    Do,
    End,
    If,
    Else,
    Select,
    When,
    Otherwise,
    Leave,
    Iterate,
    Exit,
    Return,
    Call,
    CallOn,
    CallOff,
    Signal,
    SignalValue,
    SignalOn,
    SignalOff,
    Procedure,
    Parse,
    Drop,
    Address,
    AddressValue,
    AddressSwap,
    AddressCommand,
    Options,
    Numeric,
    Trace,
    Interpret,
    Upper,
    Push,
    Queue
};

enum class ParseSource { Arg, Var, Value, Pull, Source, Version, Numeric, External };

// A name in PROCEDURE EXPOSE, DROP or UPPER: a variable, or `(name)` meaning the variable
// and then every word of its value.
struct NameRef {
    ExprPtr ref;
    bool indirect = false;
};

struct Instruction {
    Op op = Op::Nop;
    SourceLocation where; // where the clause starts
    ExprPtr expr;         // the clause's main expression, if any
    ExprPtr target;       // Assign target, DO control variable
    std::string name;     // label, routine, environment, condition, NUMERIC/ADDRESS word
    std::string name2;    // NAME label of CALL/SIGNAL ON
    std::vector<ExprPtr> args;

    // DO: the parts of the loop; order lists 'T', 'B', 'F' in the order they were written.
    ExprPtr doTo, doBy, doFor, doWhile, doUntil;
    bool forever = false;
    bool repetitive = false;
    std::string order;

    ParseSource source = ParseSource::Arg;
    bool upper = false;
    Template parse;
    std::vector<NameRef> names;

    // Structure: DO/SELECT -> its END; END -> its DO/SELECT; IF -> where to go when false;
    // ELSE -> past its instruction; WHEN -> the next WHEN/OTHERWISE/END.
    size_t jump = 0;
};

struct Program {
    std::vector<Instruction> code;
    // First occurrence of each label, as REXX searches them.
    std::unordered_map<std::string, size_t> labels;
};

// Parses tokens into a program. Throws RexxError for every syntax error, located where the
// offending construct starts.
Program parseProgram(std::vector<Token> tokens);

// The variable reference for a symbol: Variable, Stem, Compound, or Literal for a constant.
ExprPtr symbolExpr(const std::string& name, bool constant, const SourceLocation& where);

} // namespace rs::rexx
