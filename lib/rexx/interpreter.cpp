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

struct ControlStack {
    std::vector<LoopFrame> frames;
};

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

Interpreter::Completion Interpreter::execute(const Program& program, size_t pc, Activation& act,
                                             bool interpreted) {
    struct Restore {
        Interpreter& in;
        Activation* saved;
        ~Restore() { in.current_ = saved; }
    } restore{*this, current_};
    current_ = &act;
    ControlStack stack;
    Completion done;
    bool finished = false;
    while (!finished && pc < program.code.size()) {
        size_t clause = pc;
        try {
            executeClause(program, pc, act, interpreted, stack, done, finished);
        } catch (SignalTo& s) {
            if (interpreted) throw;
            stack.frames.clear();
            pc = s.index + 1;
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
            stack.frames.clear();
            pc = label->second + 1;
        }
    }
    return done;
}

void Interpreter::executeClause(const Program& program, size_t& pc, Activation& act,
                                bool interpreted, ControlStack& stack, Completion& done,
                                bool& finished) {
    const Instruction& ins = program.code[pc];
    countClause(ins.where);
    bool procedureAllowed = act.procedureAllowed;
    if (ins.op != Op::Label) act.procedureAllowed = false;

    // Tests the conditions at the top of a loop (TO, FOR, WHILE); false ends it.
    auto continues = [&](LoopFrame& f) {
        const Instruction& d = program.code[f.open];
        if (d.target && f.to) {
            std::string text = fetch(*d.target);
            std::optional<int64_t> small =
                f.toInteger ? smallInteger(text, act.numeric.digits) : std::nullopt;
            int c;
            if (small && act.numeric.fuzz == 0)
                c = *small < *f.toInteger ? -1 : (*small > *f.toInteger ? 1 : 0);
            else
                c = compareNumbers(number(text, d.target->where, "DO control variable"), *f.to,
                                   act.numeric);
            if (f.by.negative ? c < 0 : c > 0) return false;
        }
        if (f.remaining) {
            if (*f.remaining <= 0) return false;
            --*f.remaining;
        }
        if (d.doWhile && !truth(evaluate(*d.doWhile), d.doWhile->where)) return false;
        return true;
    };
    // The END of a loop: UNTIL, step, and back to the top or out.
    auto step = [&](size_t frameIndex) {
        LoopFrame& f = stack.frames[frameIndex];
        const Instruction& d = program.code[f.open];
        size_t end = d.jump;
        if (d.doUntil && truth(evaluate(*d.doUntil), d.doUntil->where)) {
            stack.frames.resize(frameIndex);
            pc = end + 1;
            return;
        }
        if (d.target) {
            std::string text = fetch(*d.target);
            std::optional<int64_t> small =
                f.byInteger ? smallInteger(text, act.numeric.digits) : std::nullopt;
            int64_t next = 0;
            if (small && !__builtin_add_overflow(*small, *f.byInteger, &next) &&
                fitsDigits(next, act.numeric.digits)) {
                assign(*d.target, std::to_string(next));
            } else {
                Number v = number(text, d.target->where, "DO control variable");
                assign(*d.target, formatted(arithmetic(ArithOp::Add, v, f.by, act.numeric.digits)));
            }
        }
        if (continues(stack.frames[frameIndex])) {
            pc = f.open + 1;
        } else {
            stack.frames.resize(frameIndex);
            pc = end + 1;
        }
    };
    auto loopControl = [&](bool leave, const std::string& name, const SourceLocation& where) {
        for (size_t i = stack.frames.size(); i-- > 0;) {
            const LoopFrame& f = stack.frames[i];
            if (!f.loop) continue;
            const Instruction& d = program.code[f.open];
            if (!name.empty() && d.name != name) continue;
            if (leave) {
                pc = d.jump + 1;
                stack.frames.resize(i);
            } else {
                stack.frames.resize(i + 1);
                step(i);
            }
            return;
        }
        fail(28,
             name.empty()
                 ? std::string(leave ? "LEAVE" : "ITERATE") + " outside a repetitive DO loop"
                 : "no active DO loop with control variable " + name,
             where);
    };
    auto selectFrame = [&]() -> LoopFrame& {
        if (stack.frames.empty() || !stack.frames.back().select)
            fail(9,
                 std::string(ins.op == Op::When ? "WHEN" : "OTHERWISE") +
                     " outside an active SELECT",
                 ins.where);
        return stack.frames.back();
    };

    switch (ins.op) {
    case Op::Nop:
    case Op::Label:
        ++pc;
        break;
    case Op::Assign:
        assign(*ins.target, evaluate(*ins.expr));
        ++pc;
        break;
    case Op::Say:
        diags_.note(ins.where, ins.expr ? evaluate(*ins.expr) : std::string());
        ++pc;
        break;
    case Op::Command: {
        std::string text = evaluate(*ins.expr);
        command(act.address, text, ins.where);
        ++pc;
        break;
    }
    case Op::AddressCommand: {
        std::string text = evaluate(*ins.expr);
        command(ins.name, text, ins.where);
        ++pc;
        break;
    }
    case Op::Address:
        act.previousAddress = act.address;
        act.address = ins.name;
        ++pc;
        break;
    case Op::AddressValue: {
        std::string env = evaluate(*ins.expr);
        act.previousAddress = act.address;
        act.address = env;
        ++pc;
        break;
    }
    case Op::AddressSwap:
        std::swap(act.address, act.previousAddress);
        ++pc;
        break;
    case Op::If:
        pc = truth(evaluate(*ins.expr), ins.expr->where) ? pc + 1 : ins.jump;
        break;
    case Op::Else:
        pc = ins.jump;
        break;
    case Op::Do: {
        LoopFrame f;
        f.open = pc;
        if (!ins.repetitive) {
            stack.frames.push_back(f);
            ++pc;
            break;
        }
        f.loop = true;
        if (ins.target) {
            Number init = number(evaluate(*ins.expr), ins.expr->where, "DO initial value");
            for (char c : ins.order) {
                if (c == 'T') {
                    std::string v = evaluate(*ins.doTo);
                    f.to = number(v, ins.doTo->where, "TO value");
                    f.toInteger = smallInteger(v, act.numeric.digits);
                }
                if (c == 'B') {
                    std::string v = evaluate(*ins.doBy);
                    f.by = number(v, ins.doBy->where, "BY value");
                    f.byInteger = smallInteger(v, act.numeric.digits);
                }
                if (c == 'F') {
                    std::string v = evaluate(*ins.doFor);
                    auto n =
                        wholeNumber(number(v, ins.doFor->where, "FOR value"), act.numeric.digits);
                    if (!n || *n < 0)
                        fail(26, "FOR needs a whole number 0 or more, found " + showValue(v),
                             ins.doFor->where);
                    f.remaining = *n;
                }
            }
            assign(*ins.target,
                   formatted(arithmetic(ArithOp::Add, init, fromInteger(0), act.numeric.digits)));
        } else if (ins.expr) {
            std::string v = evaluate(*ins.expr);
            std::optional<Number> n = parseNumber(v);
            std::optional<int64_t> count = n ? wholeNumber(*n, act.numeric.digits) : std::nullopt;
            if (!count)
                fail(26, "DO needs a whole number of repetitions, found " + showValue(v),
                     ins.expr->where);
            if (*count < 0)
                fail(33, "DO needs 0 or more repetitions, found " + showValue(v), ins.expr->where);
            f.remaining = *count;
        }
        stack.frames.push_back(f);
        if (continues(stack.frames.back())) {
            ++pc;
        } else {
            stack.frames.pop_back();
            pc = ins.jump + 1;
        }
        break;
    }
    case Op::End: {
        if (stack.frames.empty() || stack.frames.back().open != ins.jump)
            fail(10, "END of a DO or SELECT that is not active (was it entered by SIGNAL?)",
                 ins.where);
        LoopFrame& f = stack.frames.back();
        if (f.select && !f.matched)
            fail(7, "no WHEN was true and the SELECT has no OTHERWISE", program.code[f.open].where);
        if (f.loop) {
            step(stack.frames.size() - 1);
        } else {
            stack.frames.pop_back();
            ++pc;
        }
        break;
    }
    case Op::Select: {
        LoopFrame f;
        f.open = pc;
        f.select = true;
        stack.frames.push_back(f);
        ++pc;
        break;
    }
    case Op::When: {
        LoopFrame& f = selectFrame();
        if (f.matched) {
            pc = program.code[f.open].jump;
        } else if (truth(evaluate(*ins.expr), ins.expr->where)) {
            f.matched = true;
            ++pc;
        } else {
            pc = ins.jump;
        }
        break;
    }
    case Op::Otherwise: {
        LoopFrame& f = selectFrame();
        if (f.matched) {
            pc = program.code[f.open].jump;
        } else {
            f.matched = true;
            ++pc;
        }
        break;
    }
    case Op::Leave:
    case Op::Iterate:
        loopControl(ins.op == Op::Leave, ins.name, ins.where);
        break;
    case Op::Exit:
        if (ins.expr) evaluate(*ins.expr);
        throw ExitProgram{};
    case Op::Return: {
        std::optional<std::string> value;
        if (ins.expr) value = evaluate(*ins.expr);
        if (!act.internal) throw ExitProgram{};
        done.returned = true;
        done.value = std::move(value);
        finished = true;
        break;
    }
    case Op::Call: {
        Args args;
        for (const auto& a : ins.args) {
            if (a)
                args.emplace_back(evaluate(*a));
            else
                args.emplace_back(std::nullopt);
        }
        std::optional<std::string> r =
            invoke(ins.name, ins.target->quotedName, std::move(args), ins.where, false);
        if (r)
            act.pool->setSimple("RESULT", *r);
        else
            act.pool->dropSimple("RESULT");
        ++pc;
        break;
    }
    case Op::CallOn:
    case Op::SignalOn: {
        Trap& t = act.traps[static_cast<size_t>(conditionNamed(ins.name))];
        t.enabled = true;
        t.viaCall = ins.op == Op::CallOn;
        t.delayed = false;
        t.label = ins.name2;
        ++pc;
        break;
    }
    case Op::CallOff:
    case Op::SignalOff:
        act.traps[static_cast<size_t>(conditionNamed(ins.name))].enabled = false;
        ++pc;
        break;
    case Op::Signal:
        jumpTo(ins.name, ins.where);
    case Op::SignalValue:
        jumpTo(evaluate(*ins.expr), ins.where);
    case Op::Procedure:
        if (!procedureAllowed || interpreted)
            fail(17, "PROCEDURE must be the first instruction of a called routine", ins.where);
        procedure(ins, act);
        ++pc;
        break;
    case Op::Parse:
        parseInstruction(ins);
        ++pc;
        break;
    case Op::Drop:
        for (const NameRef& n : ins.names) {
            if (!n.indirect) {
                drop(*n.ref);
                continue;
            }
            std::string list = fetch(*n.ref);
            size_t i = 0;
            while (i < list.size()) {
                while (i < list.size() && isWhite(list[i])) ++i;
                size_t j = i;
                while (j < list.size() && !isWhite(list[j])) ++j;
                if (j > i) {
                    std::string word = upperCase(list.substr(i, j - i));
                    if (!isSymbolChar(word[0]) || (word[0] >= '0' && word[0] <= '9') ||
                        word[0] == '.')
                        fail(20, showValue(word) + " in the DROP list is not a variable name",
                             n.ref->where);
                    drop(*symbolExpr(word, false, n.ref->where));
                }
                i = j;
            }
        }
        ++pc;
        break;
    case Op::Upper:
        for (const NameRef& n : ins.names) {
            bool exists = false;
            std::string name =
                n.ref->kind == ExprKind::Compound ? n.ref->text + tailOf(*n.ref) : n.ref->text;
            std::string v = variableValue(name, &exists);
            if (exists) assign(*n.ref, upperCase(v));
        }
        ++pc;
        break;
    case Op::Options: {
        std::string words = ins.expr ? upperCase(evaluate(*ins.expr)) : std::string();
        std::vector<std::string> list;
        size_t i = 0;
        while (i < words.size()) {
            while (i < words.size() && isWhite(words[i])) ++i;
            size_t j = i;
            while (j < words.size() && !isWhite(words[j])) ++j;
            if (j > i) list.push_back(words.substr(i, j - i));
            i = j;
        }
        if (list.empty()) {
            // ARexx: OPTIONS alone goes back to the defaults.
            results_ = false;
            failAt_ = 0;
        }
        for (size_t k = 0; k < list.size(); ++k) {
            if (list[k] == "RESULTS") results_ = true;
            if (list[k] == "FAILAT" && k + 1 < list.size()) {
                auto n = parseNumber(list[k + 1]);
                auto v = n ? wholeNumber(*n, act.numeric.digits) : std::nullopt;
                if (!v)
                    fail(26, "OPTIONS FAILAT needs a whole number, found " + showValue(list[k + 1]),
                         ins.where);
                failAt_ = *v;
                ++k;
            }
            // Any other option is one this implementation does not know, which REXX ignores.
        }
        ++pc;
        break;
    }
    case Op::Numeric: {
        auto wholeArg = [&](const char* what, int fallback) -> int {
            if (!ins.expr) return fallback;
            std::string v = evaluate(*ins.expr);
            auto n = parseNumber(v);
            auto w = n ? wholeNumber(*n, act.numeric.digits) : std::nullopt;
            if (!w)
                fail(26,
                     std::string("NUMERIC ") + what + " needs a whole number, found " +
                         showValue(v),
                     ins.expr->where);
            if (*w < 0 || *w > kMaxDigits)
                fail(33,
                     std::string("NUMERIC ") + what + " " + v + " is outside 0.." +
                         std::to_string(kMaxDigits),
                     ins.expr->where);
            return static_cast<int>(*w);
        };
        if (ins.name == "DIGITS") {
            int d = wholeArg("DIGITS", 9);
            if (d < 1) fail(33, "NUMERIC DIGITS must be at least 1", ins.where);
            if (d <= act.numeric.fuzz)
                fail(33,
                     "NUMERIC DIGITS " + std::to_string(d) + " must be larger than FUZZ " +
                         std::to_string(act.numeric.fuzz),
                     ins.where);
            act.numeric.digits = d;
        } else if (ins.name == "FUZZ") {
            int f = wholeArg("FUZZ", 0);
            if (f >= act.numeric.digits)
                fail(33,
                     "NUMERIC FUZZ " + std::to_string(f) + " must be smaller than DIGITS " +
                         std::to_string(act.numeric.digits),
                     ins.where);
            act.numeric.fuzz = f;
        } else {
            std::string form = ins.expr ? evaluate(*ins.expr) : ins.name2;
            if (form == "SCIENTIFIC")
                act.numeric.engineering = false;
            else if (form == "ENGINEERING")
                act.numeric.engineering = true;
            else
                fail(33, "NUMERIC FORM must be SCIENTIFIC or ENGINEERING, found " + showValue(form),
                     ins.where);
        }
        ++pc;
        break;
    }
    case Op::Trace: {
        std::string setting = ins.expr ? evaluate(*ins.expr) : "N";
        std::string s = upperCase(setting);
        size_t i = 0;
        while (i < s.size() && (s[i] == '?' || s[i] == '!')) ++i;
        bool ok = true;
        if (i < s.size()) {
            if (parseNumber(s)) {
                ok = wholeNumber(*parseNumber(s), act.numeric.digits).has_value();
            } else {
                ok = std::string_view("ACEFILNOR").find(s[i]) != std::string_view::npos;
            }
        }
        if (!ok) fail(24, showValue(setting) + " is not a TRACE setting", ins.where);
        if (!parseNumber(s)) act.trace = s.empty() ? "N" : s;
        ++pc;
        break;
    }
    case Op::Interpret:
        interpret(ins, act, done, finished);
        if (!finished) ++pc;
        break;
    case Op::Push:
        queue_.push_front(ins.expr ? evaluate(*ins.expr) : std::string());
        ++pc;
        break;
    case Op::Queue:
        queue_.push_back(ins.expr ? evaluate(*ins.expr) : std::string());
        ++pc;
        break;
    }
}

void Interpreter::interpret(const Instruction& ins, Activation& act, Completion& done,
                            bool& finished) {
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
    Completion c = execute(inner, 0, act, true);
    if (c.returned) {
        done = std::move(c);
        finished = true;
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

void Interpreter::procedure(const Instruction& ins, Activation& act) {
    VariablePool& caller = *act.callerPool;
    act.ownPool = std::make_unique<VariablePool>();
    VariablePool& pool = *act.ownPool;
    act.pool = &pool;
    auto expose = [&](const Expr& ref) {
        switch (ref.kind) {
        case ExprKind::Variable:
            pool.exposeSimple(caller, ref.text);
            break;
        case ExprKind::Stem:
            pool.exposeStem(caller, ref.text);
            break;
        case ExprKind::Compound:
            pool.exposeCompound(caller, ref.text, tailOf(ref));
            break;
        default:
            break;
        }
    };
    for (const NameRef& n : ins.names) {
        expose(*n.ref);
        if (!n.indirect) continue;
        std::string list = fetch(*n.ref);
        size_t i = 0;
        while (i < list.size()) {
            while (i < list.size() && isWhite(list[i])) ++i;
            size_t j = i;
            while (j < list.size() && !isWhite(list[j])) ++j;
            if (j > i) {
                std::string word = upperCase(list.substr(i, j - i));
                if ((word[0] >= '0' && word[0] <= '9') || word[0] == '.' ||
                    !std::all_of(word.begin(), word.end(), isSymbolChar))
                    fail(20, showValue(word) + " in the EXPOSE list is not a variable name",
                         n.ref->where);
                expose(*symbolExpr(word, false, n.ref->where));
            }
            i = j;
        }
    }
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

void Interpreter::parseInstruction(const Instruction& ins) {
    Activation& act = *current_;
    std::vector<std::string> sources;
    switch (ins.source) {
    case ParseSource::Arg:
        for (const auto& a : act.args) sources.push_back(a.value_or(""));
        break;
    case ParseSource::Pull:
        if (queue_.empty())
            fail(48,
                 "PULL reads the terminal when the queue is empty, and a scene compiler has no "
                 "input",
                 ins.where);
        sources.push_back(queue_.front());
        queue_.pop_front();
        break;
    case ParseSource::External:
        fail(48, "PARSE EXTERNAL reads the terminal, and a scene compiler has no input", ins.where);
    case ParseSource::Source:
        sources.push_back(
            std::string("RSC ") +
            (act.internal ? (act.asFunction ? "FUNCTION " : "SUBROUTINE ") : "COMMAND ") +
            source_.path());
        break;
    case ParseSource::Version:
        sources.push_back("REXX-rsc_" RS_VERSION_STRING " 5.00 1 Jan 2025");
        break;
    case ParseSource::Numeric:
        sources.push_back(std::to_string(act.numeric.digits) + " " +
                          std::to_string(act.numeric.fuzz) +
                          (act.numeric.engineering ? " ENGINEERING" : " SCIENTIFIC"));
        break;
    case ParseSource::Var:
        sources.push_back(fetch(*ins.target));
        break;
    case ParseSource::Value:
        sources.push_back(ins.expr ? evaluate(*ins.expr) : std::string());
        break;
    }
    for (size_t i = 0; i < ins.parse.size(); ++i) {
        std::string s = i < sources.size() && (i == 0 || ins.source == ParseSource::Arg)
                            ? sources[i]
                            : std::string();
        if (ins.upper) s = upperCase(std::move(s));
        parseTemplate(ins.parse[i], s);
    }
}

void Interpreter::parseTemplate(const std::vector<TemplateItem>& items, const std::string& s) {
    const size_t len = s.size();
    size_t start = 0, lastMatch = 0;
    std::vector<const TemplateItem*> pending;
    // Gives the pending targets the words of s[begin, end): one word each, the rest to the
    // last.
    auto assignSection = [&](size_t begin, size_t end) {
        std::string_view section = std::string_view(s).substr(begin, end > begin ? end - begin : 0);
        size_t p = 0;
        for (size_t k = 0; k < pending.size(); ++k) {
            std::string value;
            if (k + 1 == pending.size()) {
                value = std::string(section.substr(std::min(p, section.size())));
            } else {
                while (p < section.size() && isWhite(section[p])) ++p;
                size_t q = p;
                while (q < section.size() && !isWhite(section[q])) ++q;
                value = std::string(section.substr(p, q - p));
                p = q < section.size() ? q + 1 : q;
            }
            if (pending[k]->target) assign(*pending[k]->target, std::move(value));
        }
        pending.clear();
    };
    auto position = [&](const TemplateItem& item) -> int64_t {
        if (!item.target) return item.position;
        std::string v = fetch(*item.target);
        auto n = parseNumber(v);
        auto w = n ? wholeNumber(*n, current_->numeric.digits) : std::nullopt;
        if (!w || *w < 0)
            fail(26,
                 "a position in a template must be a whole number 0 or more, found " + showValue(v),
                 item.where);
        return *w;
    };
    for (const TemplateItem& item : items) {
        switch (item.kind) {
        case TemplateKind::Target:
            pending.push_back(&item);
            break;
        case TemplateKind::Literal:
        case TemplateKind::VarPattern: {
            std::string pattern =
                item.kind == TemplateKind::Literal ? item.text : fetch(*item.target);
            size_t found = pattern.empty() ? std::string::npos : s.find(pattern, start);
            if (found == std::string::npos) {
                assignSection(start, len);
                start = lastMatch = len;
            } else {
                assignSection(start, found);
                lastMatch = found;
                start = found + pattern.size();
            }
            break;
        }
        case TemplateKind::Absolute:
        case TemplateKind::Relative: {
            int64_t target;
            if (item.kind == TemplateKind::Absolute) {
                target = position(item) - 1;
                if (target < 0) target = 0;
            } else {
                int64_t delta = position(item);
                target = static_cast<int64_t>(lastMatch) + (item.negative ? -delta : delta);
            }
            target = std::clamp<int64_t>(target, 0, static_cast<int64_t>(len));
            size_t t = static_cast<size_t>(target);
            assignSection(start, t > start ? t : len);
            start = lastMatch = t;
            break;
        }
        }
    }
    assignSection(start, len);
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
