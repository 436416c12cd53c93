#include "rexx/interpreter.h"

#include "rexx/errors.h"
#include "rexx/lexer.h"

#include <algorithm>
#include <cctype>
#include <new>

namespace rs::rexx {

namespace {

// Control flow that crosses C++ frames inside the interpreter; none leaves Interpreter::run.
struct SignalTo {
    size_t index; // the label's instruction in the main program
};
struct ExitProgram {};
struct HostStop {};
// Limits: a runaway program is stopped, whatever its SIGNAL ON SYNTAX says.
struct FatalError {
    RexxError error;
};

constexpr std::array<const char*, kConditionCount> kConditionNames{
    "ERROR", "FAILURE", "HALT", "NOVALUE", "SYNTAX", "NOTREADY"};

Condition conditionNamed(const std::string& name) {
    for (size_t i = 0; i < kConditionCount; ++i)
        if (name == kConditionNames[i]) return static_cast<Condition>(i);
    return Condition::Error;
}

std::string showValue(const std::string& s) {
    return quote(s);
}

} // namespace

std::string upperCase(std::string s) {
    for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    return s;
}

bool isRayStormPort(std::string_view name) {
    std::string u = upperCase(std::string(name));
    if (u == "RAYSTORM") return true;
    if (u.rfind("RAYSTORM.", 0) != 0 || u.size() == 9) return false;
    return std::all_of(u.begin() + 9, u.end(), [](char c) { return c >= '0' && c <= '9'; });
}

Interpreter::Interpreter(const Program& program, const SourceFile& source, CommandHost& host,
                         DiagnosticEngine& diags, const Options& options)
    : program_(program), source_(source), host_(host), diags_(diags), options_(options) {
    seedRandom(options.randomSeed);
}

bool Interpreter::run() {
    VariablePool pool;
    Activation main;
    main.pool = &pool;
    main.address = main.previousAddress = "RAYSTORM";
    try {
        try {
            execute(program_, 0, main, false);
            return true;
        } catch (ExitProgram&) {
            return true;
        } catch (HostStop&) {
            return false;
        } catch (RexxError& e) {
            diags_.error(e.where, e.message());
        } catch (FatalError& f) {
            diags_.error(f.error.where, f.error.message());
        } catch (SignalTo&) {
            diags_.error({}, "REXX error 49: Interpretation error: SIGNAL escaped its program");
        }
    } catch (std::bad_alloc&) {
        diags_.error({}, RexxError{5, "out of memory", {}}.message());
    } catch (std::exception& e) {
        diags_.error({}, RexxError{49, e.what(), {}}.message());
    }
    return false;
}

void Interpreter::countClause(const SourceLocation& where) {
    if (++clauses_ > options_.maxClauses)
        throw FatalError{RexxError{5,
                                   "more than " + std::to_string(options_.maxClauses) +
                                       " clauses executed; is this an endless loop?",
                                   where}};
}

Completion Interpreter::execute(const Program& program, size_t pc, Activation& act,
                                bool interpreted) {
    struct Restore {
        Interpreter& in;
        Activation* saved;
        ~Restore() { in.current_ = saved; }
    } restore{*this, current_};
    current_ = &act;
    Execution ex(program, act, interpreted, pc);
    while (!ex.finished && ex.pc < program.code.size()) {
        size_t clause = ex.pc;
        try {
            executeClause(ex);
        } catch (SignalTo& s) {
            if (interpreted) throw;
            ex.frames.clear();
            ex.pc = s.index + 1;
        } catch (RexxError& e) {
            if (e.trapChecked) throw;
            e.trapChecked = true;
            if (!e.where.valid()) e.where = program.code[clause].where;
            Trap& t = act.traps[static_cast<size_t>(Condition::Syntax)];
            if (!t.enabled) throw;
            auto label = program_.labels.find(t.label);
            if (label == program_.labels.end())
                throw FatalError{
                    RexxError{16, "label " + t.label + " for SIGNAL ON SYNTAX not found", e.where}};
            t.enabled = false;
            act.pool->setSimple("RC", std::to_string(e.number));
            act.pool->setSimple("SIGL", std::to_string(e.where.line));
            act.condition = {"SYNTAX", e.message(), "SIGNAL", "OFF", true};
            if (interpreted) throw SignalTo{label->second};
            ex.frames.clear();
            ex.pc = label->second + 1;
        }
    }
    return std::move(ex.done);
}

// One clause: the instructions of one line or two run here, the others in their executor.
void Interpreter::executeClause(Execution& ex) {
    const Instruction& ins = ex.program.code[ex.pc];
    Activation& act = ex.act;
    countClause(ins.where);
    // PROCEDURE is allowed only as the first clause after a routine's label.
    bool procedureAllowed = act.procedureAllowed;
    if (ins.op != Op::Label) act.procedureAllowed = false;

    switch (ins.op) {
    case Op::Nop:
    case Op::Label:
        break;
    case Op::Assign:
        assign(*ins.target, evaluate(*ins.expr));
        break;
    case Op::Say:
        diags_.note(ins.where, ins.expr ? evaluate(*ins.expr) : std::string());
        break;
    case Op::Command: {
        std::string text = evaluate(*ins.expr);
        command(act.address, text, ins.where);
        break;
    }
    case Op::AddressCommand: {
        std::string text = evaluate(*ins.expr);
        command(ins.name, text, ins.where);
        break;
    }
    case Op::Address:
    case Op::AddressValue:
    case Op::AddressSwap:
        addressInstruction(ins, act);
        break;
    case Op::If:
        ex.pc = truth(evaluate(*ins.expr), ins.expr->where) ? ex.pc + 1 : ins.jump;
        return;
    case Op::Else:
        ex.pc = ins.jump;
        return;
    case Op::Do:
        return doInstruction(ex, ins);
    case Op::End:
        return endInstruction(ex, ins);
    case Op::Select:
        ex.frames.emplace_back();
        ex.frames.back().open = ex.pc;
        ex.frames.back().select = true;
        break;
    case Op::When:
        return whenInstruction(ex, ins);
    case Op::Otherwise:
        return otherwiseInstruction(ex, ins);
    case Op::Leave:
    case Op::Iterate:
        return leaveOrIterate(ex, ins);
    case Op::Exit:
        if (ins.expr) evaluate(*ins.expr);
        throw ExitProgram{};
    case Op::Return:
        return returnInstruction(ex, ins);
    case Op::Call:
        callInstruction(ins, act);
        break;
    case Op::CallOn:
    case Op::SignalOn:
    case Op::CallOff:
    case Op::SignalOff:
        trapInstruction(ins, act);
        break;
    case Op::Signal:
        jumpTo(ins.name, ins.where);
    case Op::SignalValue:
        jumpTo(evaluate(*ins.expr), ins.where);
    case Op::Procedure:
        if (!procedureAllowed || ex.interpreted)
            fail(17, "PROCEDURE must be the first instruction of a called routine", ins.where);
        procedureInstruction(ins, act);
        break;
    case Op::Parse:
        parseInstruction(ins);
        break;
    case Op::Drop:
        dropInstruction(ins);
        break;
    case Op::Upper:
        upperInstruction(ins);
        break;
    case Op::Options:
        optionsInstruction(ins, act);
        break;
    case Op::Numeric:
        numericInstruction(ins, act);
        break;
    case Op::Trace:
        traceInstruction(ins, act);
        break;
    case Op::Interpret:
        return interpretInstruction(ex, ins);
    case Op::Push:
        queue_.push_front(ins.expr ? evaluate(*ins.expr) : std::string());
        break;
    case Op::Queue:
        queue_.push_back(ins.expr ? evaluate(*ins.expr) : std::string());
        break;
    }
    ++ex.pc;
}

void Interpreter::returnInstruction(Execution& ex, const Instruction& ins) {
    std::optional<std::string> value;
    if (ins.expr) value = evaluate(*ins.expr);
    if (!ex.act.internal) throw ExitProgram{};
    ex.done.returned = true;
    ex.done.value = std::move(value);
    ex.finished = true;
}

// CALL ON / SIGNAL ON condition [NAME label], and their OFF.
void Interpreter::trapInstruction(const Instruction& ins, Activation& act) {
    Trap& t = act.traps[static_cast<size_t>(conditionNamed(ins.name))];
    if (ins.op == Op::CallOff || ins.op == Op::SignalOff) {
        t.enabled = false;
        return;
    }
    t.enabled = true;
    t.viaCall = ins.op == Op::CallOn;
    t.delayed = false;
    t.label = ins.name2;
}

void Interpreter::interpretInstruction(Execution& ex, const Instruction& ins) {
    std::string code = evaluate(*ins.expr);
    if (depth_ >= options_.maxCallDepth)
        throw FatalError{RexxError{11,
                                   "more than " + std::to_string(options_.maxCallDepth) +
                                       " nested calls and INTERPRETs",
                                   ins.where}};
    Program inner;
    try {
        std::vector<Token> tokens = tokenize(nullptr, code);
        // The interpreted text has no file of its own; its clauses are the INTERPRET's.
        for (Token& t : tokens) t.where = ins.where;
        inner = parseProgram(std::move(tokens));
    } catch (RexxError& e) {
        e.where = ins.where;
        e.detail +=
            e.detail.empty() ? "in the code INTERPRET runs" : " (in the code INTERPRET runs)";
        throw;
    }
    if (!inner.labels.empty()) fail(47, "the code INTERPRET runs cannot contain labels", ins.where);
    ++depth_;
    struct Depth {
        unsigned& d;
        ~Depth() { --d; }
    } guard{depth_};
    Completion c = execute(inner, 0, ex.act, true);
    if (c.returned) {
        ex.done = std::move(c);
        ex.finished = true;
    } else {
        ++ex.pc;
    }
}

bool Interpreter::truth(const std::string& value, const SourceLocation& where) {
    if (value == "1") return true;
    if (value == "0") return false;
    fail(34, "expected 0 or 1, found " + showValue(value), where);
}

Number Interpreter::number(const std::string& value, const SourceLocation& where,
                           const char* role) {
    std::optional<Number> n = parseNumber(value);
    if (!n) fail(41, std::string(role) + " " + showValue(value) + " is not a number", where);
    return std::move(*n);
}

std::string Interpreter::tailOf(const Expr& e) {
    std::string tail;
    for (size_t i = 0; i < e.tail.size(); ++i) {
        if (i) tail.push_back('.');
        const TailPart& p = e.tail[i];
        if (p.variable) {
            const std::string* v = current_->pool->simple(p.text);
            tail += v ? *v : p.text;
        } else {
            tail += p.text;
        }
    }
    return tail;
}

std::string Interpreter::fetch(const Expr& e) {
    const std::string* v = nullptr;
    std::string name;
    switch (e.kind) {
    case ExprKind::Variable:
        v = current_->pool->simple(e.text);
        if (v) return *v;
        name = e.text;
        break;
    case ExprKind::Stem:
        v = current_->pool->stemValue(e.text);
        if (v) return *v;
        name = e.text;
        break;
    case ExprKind::Compound: {
        std::string tail = tailOf(e);
        v = current_->pool->compound(e.text, tail);
        if (v) return *v;
        name = e.text + tail;
        break;
    }
    default:
        return evaluate(e);
    }
    if (current_->traps[static_cast<size_t>(Condition::NoValue)].enabled)
        raise(Condition::NoValue, name, e.where);
    return name;
}

void Interpreter::assign(const Expr& target, std::string value) {
    VariablePool& pool = *current_->pool;
    switch (target.kind) {
    case ExprKind::Variable:
        pool.setSimple(target.text, std::move(value));
        break;
    case ExprKind::Stem:
        pool.setStem(target.text, value);
        break;
    case ExprKind::Compound:
        pool.setCompound(target.text, tailOf(target), std::move(value));
        break;
    default:
        fail(31, "cannot assign to " + target.text, target.where);
    }
}

void Interpreter::drop(const Expr& target) {
    VariablePool& pool = *current_->pool;
    switch (target.kind) {
    case ExprKind::Variable:
        pool.dropSimple(target.text);
        break;
    case ExprKind::Stem:
        pool.dropStem(target.text);
        break;
    case ExprKind::Compound:
        pool.dropCompound(target.text, tailOf(target));
        break;
    default:
        break;
    }
}

std::string Interpreter::variableValue(const std::string& symbol, bool* exists) {
    ExprPtr e = symbolExpr(symbol, false, {});
    const std::string* v = nullptr;
    if (e->kind == ExprKind::Variable) v = current_->pool->simple(e->text);
    if (e->kind == ExprKind::Stem) v = current_->pool->stemValue(e->text);
    if (e->kind == ExprKind::Compound) v = current_->pool->compound(e->text, tailOf(*e));
    if (exists) *exists = v != nullptr;
    if (v) return *v;
    return e->kind == ExprKind::Compound ? e->text + tailOf(*e) : symbol;
}

void Interpreter::assignSymbol(const std::string& symbol, const std::string& value) {
    ExprPtr e = symbolExpr(symbol, false, {});
    assign(*e, value);
}

std::string Interpreter::evaluate(const Expr& e) {
    switch (e.kind) {
    case ExprKind::Literal:
        return e.text;
    case ExprKind::Variable:
    case ExprKind::Stem:
    case ExprKind::Compound:
        return fetch(e);
    case ExprKind::Function:
        return evaluateFunction(e);
    case ExprKind::Unary: {
        std::string v = evaluate(*e.operands[0]);
        if (e.unary == UnaryOp::Not) return truth(v, e.operands[0]->where) ? "0" : "1";
        Number n =
            number(v, e.operands[0]->where,
                   e.unary == UnaryOp::Minus ? "operand of prefix -" : "operand of prefix +");
        try {
            return formatted(
                arithmetic(e.unary == UnaryOp::Minus ? ArithOp::Subtract : ArithOp::Add,
                           fromInteger(0), n, current_->numeric.digits));
        } catch (RexxError& err) {
            if (!err.where.valid()) err.where = e.where;
            throw;
        }
    }
    case ExprKind::Binary:
        return evaluateBinary(e);
    }
    return {};
}

namespace {

// REXX's non-strict string comparison: leading and trailing blanks do not count, and the
// shorter string is padded with blanks.
int compareLoosely(const std::string& a, const std::string& b) {
    auto trim = [](const std::string& s) {
        size_t i = 0, j = s.size();
        while (i < j && isWhite(s[i])) ++i;
        while (j > i && isWhite(s[j - 1])) --j;
        return std::string_view(s).substr(i, j - i);
    };
    std::string_view x = trim(a), y = trim(b);
    size_t n = std::max(x.size(), y.size());
    for (size_t i = 0; i < n; ++i) {
        unsigned char cx = i < x.size() ? static_cast<unsigned char>(x[i]) : ' ';
        unsigned char cy = i < y.size() ? static_cast<unsigned char>(y[i]) : ' ';
        if (cx != cy) return cx < cy ? -1 : 1;
    }
    return 0;
}

int compareStrictly(const std::string& a, const std::string& b) {
    size_t n = std::min(a.size(), b.size());
    for (size_t i = 0; i < n; ++i) {
        unsigned char ca = static_cast<unsigned char>(a[i]), cb = static_cast<unsigned char>(b[i]);
        if (ca != cb) return ca < cb ? -1 : 1;
    }
    if (a.size() == b.size()) return 0;
    return a.size() < b.size() ? -1 : 1;
}

} // namespace

std::string Interpreter::evaluateBinary(const Expr& e) {
    std::string l = evaluate(*e.operands[0]);
    std::string r = evaluate(*e.operands[1]);
    const NumericSettings& ns = current_->numeric;
    if (e.binary <= BinaryOp::Remainder ||
        (e.binary >= BinaryOp::Equal && e.binary <= BinaryOp::LessEqual && ns.fuzz == 0)) {
        std::optional<int64_t> a = smallInteger(l, ns.digits), b;
        if (a) b = smallInteger(r, ns.digits);
        if (a && b) {
            int64_t v = 0;
            bool exact = true;
            switch (e.binary) {
            case BinaryOp::Add:
                exact = !__builtin_add_overflow(*a, *b, &v);
                break;
            case BinaryOp::Subtract:
                exact = !__builtin_sub_overflow(*a, *b, &v);
                break;
            case BinaryOp::Multiply:
                exact = !__builtin_mul_overflow(*a, *b, &v);
                break;
            case BinaryOp::IntegerDivide:
                exact = *b != 0;
                if (exact) v = *a / *b;
                break;
            case BinaryOp::Remainder:
                exact = *b != 0;
                if (exact) v = *a % *b;
                break;
            case BinaryOp::Equal:
                return *a == *b ? "1" : "0";
            case BinaryOp::NotEqual:
                return *a != *b ? "1" : "0";
            case BinaryOp::Greater:
                return *a > *b ? "1" : "0";
            case BinaryOp::Less:
                return *a < *b ? "1" : "0";
            case BinaryOp::GreaterEqual:
                return *a >= *b ? "1" : "0";
            case BinaryOp::LessEqual:
                return *a <= *b ? "1" : "0";
            default:
                exact = false;
                break;
            }
            if (exact && fitsDigits(v, ns.digits)) return std::to_string(v);
        }
    }
    auto arith = [&](ArithOp op, const char* sign) {
        std::string role = std::string("operand of ") + sign;
        Number a = number(l, e.operands[0]->where, ("left " + role).c_str());
        Number b = number(r, e.operands[1]->where, ("right " + role).c_str());
        try {
            return formatted(arithmetic(op, a, b, current_->numeric.digits));
        } catch (RexxError& err) {
            if (!err.where.valid()) err.where = e.where;
            throw;
        }
    };
    auto loose = [&]() {
        std::optional<Number> a = parseNumber(l), b = parseNumber(r);
        if (a && b) {
            try {
                return compareNumbers(*a, *b, current_->numeric);
            } catch (RexxError& err) {
                if (!err.where.valid()) err.where = e.where;
                throw;
            }
        }
        return compareLoosely(l, r);
    };
    auto flag = [](bool b) { return std::string(b ? "1" : "0"); };
    switch (e.binary) {
    case BinaryOp::Add:
        return arith(ArithOp::Add, "+");
    case BinaryOp::Subtract:
        return arith(ArithOp::Subtract, "-");
    case BinaryOp::Multiply:
        return arith(ArithOp::Multiply, "*");
    case BinaryOp::Divide:
        return arith(ArithOp::Divide, "/");
    case BinaryOp::IntegerDivide:
        return arith(ArithOp::IntegerDivide, "%");
    case BinaryOp::Remainder:
        return arith(ArithOp::Remainder, "//");
    case BinaryOp::Power:
        return arith(ArithOp::Power, "**");
    case BinaryOp::Concat:
        return l + r;
    case BinaryOp::BlankConcat:
        return l + " " + r;
    case BinaryOp::Equal:
        return flag(loose() == 0);
    case BinaryOp::NotEqual:
        return flag(loose() != 0);
    case BinaryOp::Greater:
        return flag(loose() > 0);
    case BinaryOp::Less:
        return flag(loose() < 0);
    case BinaryOp::GreaterEqual:
        return flag(loose() >= 0);
    case BinaryOp::LessEqual:
        return flag(loose() <= 0);
    case BinaryOp::StrictEqual:
        return flag(l == r);
    case BinaryOp::StrictNotEqual:
        return flag(l != r);
    case BinaryOp::StrictGreater:
        return flag(compareStrictly(l, r) > 0);
    case BinaryOp::StrictLess:
        return flag(compareStrictly(l, r) < 0);
    case BinaryOp::StrictGreaterEqual:
        return flag(compareStrictly(l, r) >= 0);
    case BinaryOp::StrictLessEqual:
        return flag(compareStrictly(l, r) <= 0);
    case BinaryOp::And: {
        bool a = truth(l, e.operands[0]->where), b = truth(r, e.operands[1]->where);
        return flag(a && b);
    }
    case BinaryOp::Or: {
        bool a = truth(l, e.operands[0]->where), b = truth(r, e.operands[1]->where);
        return flag(a || b);
    }
    case BinaryOp::Xor: {
        bool a = truth(l, e.operands[0]->where), b = truth(r, e.operands[1]->where);
        return flag(a != b);
    }
    }
    return {};
}

std::string Interpreter::evaluateFunction(const Expr& e) {
    Args args;
    args.reserve(e.operands.size());
    for (const auto& a : e.operands) {
        if (a)
            args.emplace_back(evaluate(*a));
        else
            args.emplace_back(std::nullopt);
    }
    std::optional<std::string> r = invoke(e.text, e.quotedName, std::move(args), e.where, true);
    if (!r) fail(44, e.text + " ended without RETURNing a value", e.where);
    return std::move(*r);
}

std::optional<std::string> Interpreter::invoke(const std::string& name, bool quoted, Args args,
                                               const SourceLocation& where, bool asFunction) {
    if (!quoted) {
        auto label = program_.labels.find(name);
        if (label != program_.labels.end())
            return callRoutine(label->second, std::move(args), where, asFunction);
    }
    std::optional<std::string> r;
    try {
        r = callBuiltin(*this, name, args, where);
    } catch (RexxError& err) {
        if (!err.where.valid()) err.where = where;
        throw;
    }
    if (r) return r;
    fail(43,
         "no internal routine or built-in function " + name +
             " (rsc calls no external functions or libraries)",
         where);
}

std::optional<std::string> Interpreter::callRoutine(size_t label, Args args,
                                                    const SourceLocation& where, bool asFunction) {
    if (depth_ >= options_.maxCallDepth)
        throw FatalError{RexxError{11,
                                   "more than " + std::to_string(options_.maxCallDepth) +
                                       " nested calls and INTERPRETs; is this a runaway recursion?",
                                   where}};
    Activation& caller = *current_;
    caller.pool->setSimple("SIGL", std::to_string(where.line));
    Activation callee;
    callee.pool = caller.pool;
    callee.callerPool = caller.pool;
    callee.args = std::move(args);
    callee.numeric = caller.numeric;
    callee.address = caller.address;
    callee.previousAddress = caller.previousAddress;
    callee.traps = caller.traps;
    callee.condition = caller.condition;
    callee.trace = caller.trace;
    callee.internal = true;
    callee.asFunction = asFunction;
    callee.procedureAllowed = true;
    ++depth_;
    struct Depth {
        unsigned& d;
        ~Depth() { --d; }
    } guard{depth_};
    Completion c = execute(program_, label + 1, callee, false);
    return c.value;
}

void Interpreter::command(const std::string& env, const std::string& text,
                          const SourceLocation& where) {
    VariablePool& pool = *current_->pool;
    if (!isRayStormPort(env)) {
        diags_.warning(where, "command for ADDRESS " + env +
                                  " skipped (rsc only sends commands to RAYSTORM): " + text);
        pool.setSimple("RC", "0");
        if (results_) pool.dropSimple("RESULT");
        return;
    }
    Reply reply = host_.send(Command{text, where, false});
    if (reply.stop) throw HostStop{};
    pool.setSimple("RC", std::to_string(reply.rc));
    if (results_) {
        if (reply.rc == 0 && !reply.result.empty())
            pool.setSimple("RESULT", reply.result);
        else
            pool.dropSimple("RESULT");
    }
    if (reply.rc != 0) {
        bool failure = reply.rc < 0 || (failAt_ > 0 && reply.rc >= failAt_);
        raise(failure ? Condition::Failure : Condition::Error, text, where);
    }
}

void Interpreter::raise(Condition c, const std::string& description, const SourceLocation& where) {
    Activation& act = *current_;
    Condition raised = c;
    // Without a FAILURE trap, a failed command is an ERROR, as REXX defines it.
    if (c == Condition::Failure && !act.traps[static_cast<size_t>(c)].enabled)
        raised = Condition::Error;
    Trap& t = act.traps[static_cast<size_t>(raised)];
    if (!t.enabled) return;
    std::string name = kConditionNames[static_cast<size_t>(raised)];
    if (t.viaCall) {
        if (t.delayed) return;
        auto label = program_.labels.find(t.label);
        if (label == program_.labels.end())
            fail(16, "label " + t.label + " for CALL ON " + name + " not found", where);
        act.condition = {name, description, "CALL", "DELAY", true};
        t.delayed = true;
        const std::string* result = act.pool->simple("RESULT");
        std::optional<std::string> savedResult =
            result ? std::optional<std::string>(*result) : std::nullopt;
        callRoutine(label->second, {}, where, false);
        act.traps[static_cast<size_t>(raised)].delayed = false;
        act.condition.state = "ON";
        if (savedResult)
            act.pool->setSimple("RESULT", *savedResult);
        else
            act.pool->dropSimple("RESULT");
        return;
    }
    t.enabled = false;
    act.condition = {name, description, "SIGNAL", "OFF", true};
    jumpTo(t.label, where);
}

void Interpreter::jumpTo(const std::string& label, const SourceLocation& where) {
    auto it = program_.labels.find(label);
    if (it == program_.labels.end()) it = program_.labels.find(upperCase(label));
    if (it == program_.labels.end()) fail(16, "label " + label + " not found", where);
    current_->pool->setSimple("SIGL", std::to_string(where.line));
    throw SignalTo{it->second};
}

uint64_t Interpreter::nextRandom() {
    // splitmix64: small, fast, and the same on every machine.
    uint64_t z = (random_ += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
}

void Interpreter::seedRandom(uint64_t seed) {
    random_ = seed;
}

} // namespace rs::rexx
