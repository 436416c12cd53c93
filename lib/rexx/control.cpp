// The clauses that steer: DO and its END, SELECT's WHEN and OTHERWISE, LEAVE and ITERATE.
#include "rexx/errors.h"
#include "rexx/interpreter.h"

namespace rs::rexx {

// The test at the top of a loop (TO, FOR, WHILE); false ends it.
bool Interpreter::loopContinues(Execution& ex, LoopFrame& f) {
    const Instruction& d = ex.program.code[f.open];
    const NumericSettings& ns = ex.act.numeric;
    if (d.target && f.to) {
        std::string text = fetch(*d.target);
        std::optional<int64_t> small = f.toInteger ? smallInteger(text, ns.digits) : std::nullopt;
        int c;
        if (small && ns.fuzz == 0)
            c = *small < *f.toInteger ? -1 : (*small > *f.toInteger ? 1 : 0);
        else
            c = compareNumbers(number(text, d.target->where, "DO control variable"), *f.to, ns);
        if (f.by.negative ? c < 0 : c > 0) return false;
    }
    if (f.remaining) {
        if (*f.remaining <= 0) return false;
        --*f.remaining;
    }
    if (d.doWhile && !truth(evaluate(*d.doWhile), d.doWhile->where)) return false;
    return true;
}

// The END of a loop: UNTIL, the step of the control variable, and back to the top or out.
void Interpreter::stepLoop(Execution& ex, size_t frameIndex) {
    LoopFrame& f = ex.frames[frameIndex];
    const Instruction& d = ex.program.code[f.open];
    const int digits = ex.act.numeric.digits;
    size_t end = d.jump;
    if (d.doUntil && truth(evaluate(*d.doUntil), d.doUntil->where)) {
        ex.frames.resize(frameIndex);
        ex.pc = end + 1;
        return;
    }
    if (d.target) {
        std::string text = fetch(*d.target);
        std::optional<int64_t> small = f.byInteger ? smallInteger(text, digits) : std::nullopt;
        int64_t next = 0;
        if (small && !__builtin_add_overflow(*small, *f.byInteger, &next) &&
            fitsDigits(next, digits)) {
            assign(*d.target, std::to_string(next));
        } else {
            Number v = number(text, d.target->where, "DO control variable");
            assign(*d.target, formatted(arithmetic(ArithOp::Add, v, f.by, digits)));
        }
    }
    if (loopContinues(ex, ex.frames[frameIndex])) {
        ex.pc = f.open + 1;
    } else {
        ex.frames.resize(frameIndex);
        ex.pc = end + 1;
    }
}

// DO: a simple DO group, or a loop whose TO, BY and FOR are evaluated once, in the order
// they were written.
void Interpreter::doInstruction(Execution& ex, const Instruction& ins) {
    const int digits = ex.act.numeric.digits;
    LoopFrame f;
    f.open = ex.pc;
    if (!ins.repetitive) {
        ex.frames.push_back(f);
        ++ex.pc;
        return;
    }
    f.loop = true;
    if (ins.target) {
        Number init = number(evaluate(*ins.expr), ins.expr->where, "DO initial value");
        for (char c : ins.order) {
            if (c == 'T') {
                std::string v = evaluate(*ins.doTo);
                f.to = number(v, ins.doTo->where, "TO value");
                f.toInteger = smallInteger(v, digits);
            }
            if (c == 'B') {
                std::string v = evaluate(*ins.doBy);
                f.by = number(v, ins.doBy->where, "BY value");
                f.byInteger = smallInteger(v, digits);
            }
            if (c == 'F') {
                std::string v = evaluate(*ins.doFor);
                auto n = wholeNumber(number(v, ins.doFor->where, "FOR value"), digits);
                if (!n || *n < 0)
                    fail(26, "FOR needs a whole number 0 or more, found " + quote(v),
                         ins.doFor->where);
                f.remaining = *n;
            }
        }
        assign(*ins.target, formatted(arithmetic(ArithOp::Add, init, fromInteger(0), digits)));
    } else if (ins.expr) {
        std::string v = evaluate(*ins.expr);
        std::optional<Number> n = parseNumber(v);
        std::optional<int64_t> count = n ? wholeNumber(*n, digits) : std::nullopt;
        if (!count)
            fail(26, "DO needs a whole number of repetitions, found " + quote(v), ins.expr->where);
        if (*count < 0)
            fail(33, "DO needs 0 or more repetitions, found " + quote(v), ins.expr->where);
        f.remaining = *count;
    }
    ex.frames.push_back(f);
    if (loopContinues(ex, ex.frames.back())) {
        ++ex.pc;
    } else {
        ex.frames.pop_back();
        ex.pc = ins.jump + 1;
    }
}

void Interpreter::endInstruction(Execution& ex, const Instruction& ins) {
    if (ex.frames.empty() || ex.frames.back().open != ins.jump)
        fail(10, "END of a DO or SELECT that is not active (was it entered by SIGNAL?)", ins.where);
    LoopFrame& f = ex.frames.back();
    if (f.select && !f.matched)
        fail(7, "no WHEN was true and the SELECT has no OTHERWISE", ex.program.code[f.open].where);
    if (f.loop) {
        stepLoop(ex, ex.frames.size() - 1);
    } else {
        ex.frames.pop_back();
        ++ex.pc;
    }
}

LoopFrame& Interpreter::activeSelect(Execution& ex, const Instruction& ins) {
    if (ex.frames.empty() || !ex.frames.back().select)
        fail(9,
             std::string(ins.op == Op::When ? "WHEN" : "OTHERWISE") + " outside an active SELECT",
             ins.where);
    return ex.frames.back();
}

// After a true WHEN the others are skipped: straight to the SELECT's END.
void Interpreter::whenInstruction(Execution& ex, const Instruction& ins) {
    LoopFrame& f = activeSelect(ex, ins);
    if (f.matched) {
        ex.pc = ex.program.code[f.open].jump;
    } else if (truth(evaluate(*ins.expr), ins.expr->where)) {
        f.matched = true;
        ++ex.pc;
    } else {
        ex.pc = ins.jump;
    }
}

void Interpreter::otherwiseInstruction(Execution& ex, const Instruction& ins) {
    LoopFrame& f = activeSelect(ex, ins);
    if (f.matched) {
        ex.pc = ex.program.code[f.open].jump;
    } else {
        f.matched = true;
        ++ex.pc;
    }
}

// LEAVE and ITERATE act on the innermost repetitive loop, or the one with that control
// variable; DO groups and SELECTs in between are left.
void Interpreter::leaveOrIterate(Execution& ex, const Instruction& ins) {
    bool leave = ins.op == Op::Leave;
    for (size_t i = ex.frames.size(); i-- > 0;) {
        const LoopFrame& f = ex.frames[i];
        if (!f.loop) continue;
        const Instruction& d = ex.program.code[f.open];
        if (!ins.name.empty() && d.name != ins.name) continue;
        if (leave) {
            ex.pc = d.jump + 1;
            ex.frames.resize(i);
        } else {
            ex.frames.resize(i + 1);
            stepLoop(ex, i);
        }
        return;
    }
    fail(28,
         ins.name.empty()
             ? std::string(leave ? "LEAVE" : "ITERATE") + " outside a repetitive DO loop"
             : "no active DO loop with control variable " + ins.name,
         ins.where);
}

} // namespace rs::rexx
