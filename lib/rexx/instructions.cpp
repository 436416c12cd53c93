// The instructions that are neither control flow nor conditions: ADDRESS, CALL, DROP, UPPER,
// OPTIONS, NUMERIC, TRACE, PROCEDURE and PARSE with its templates.
#include "rexx/errors.h"
#include "rexx/interpreter.h"
#include "rexx/lexer.h"

#include <algorithm>

namespace rs::rexx {

namespace {

// Calls `each` with every blank-delimited word of `list`, in upper case.
template <typename F> void forEachWordUpper(const std::string& list, F each) {
    size_t i = 0;
    while (i < list.size()) {
        while (i < list.size() && isWhite(list[i])) ++i;
        size_t j = i;
        while (j < list.size() && !isWhite(list[j])) ++j;
        if (j > i) each(upperCase(list.substr(i, j - i)));
        i = j;
    }
}

} // namespace

void Interpreter::addressInstruction(const Instruction& ins, Activation& act) {
    switch (ins.op) {
    case Op::Address:
        act.previousAddress = act.address;
        act.address = ins.name;
        break;
    case Op::AddressValue: {
        std::string env = evaluate(*ins.expr);
        act.previousAddress = act.address;
        act.address = env;
        break;
    }
    default: // ADDRESS alone swaps the current and the previous environment.
        std::swap(act.address, act.previousAddress);
        break;
    }
}

// CALL name args: RESULT is what the routine returned, dropped when it returned nothing.
void Interpreter::callInstruction(const Instruction& ins, Activation& act) {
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
}

// DROP names; `(name)` drops every variable named in name's value.
void Interpreter::dropInstruction(const Instruction& ins) {
    for (const NameRef& n : ins.names) {
        if (!n.indirect) {
            drop(*n.ref);
            continue;
        }
        forEachWordUpper(fetch(*n.ref), [&](const std::string& word) {
            if (!isSymbolChar(word[0]) || (word[0] >= '0' && word[0] <= '9') || word[0] == '.')
                fail(20, quote(word) + " in the DROP list is not a variable name", n.ref->where);
            drop(*symbolExpr(word, false, n.ref->where));
        });
    }
}

// ARexx's UPPER names: each variable that has a value, in upper case.
void Interpreter::upperInstruction(const Instruction& ins) {
    for (const NameRef& n : ins.names) {
        bool exists = false;
        std::string name =
            n.ref->kind == ExprKind::Compound ? n.ref->text + tailOf(*n.ref) : n.ref->text;
        std::string v = variableValue(name, &exists);
        if (exists) assign(*n.ref, upperCase(v));
    }
}

void Interpreter::optionsInstruction(const Instruction& ins, Activation& act) {
    std::string words = ins.expr ? upperCase(evaluate(*ins.expr)) : std::string();
    std::vector<std::string> list;
    forEachWordUpper(words, [&](const std::string& word) { list.push_back(word); });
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
                fail(26, "OPTIONS FAILAT needs a whole number, found " + quote(list[k + 1]),
                     ins.where);
            failAt_ = *v;
            ++k;
        }
        // Any other option is one this implementation does not know, which REXX ignores.
    }
}

void Interpreter::numericInstruction(const Instruction& ins, Activation& act) {
    auto wholeArg = [&](const char* what, int fallback) -> int {
        if (!ins.expr) return fallback;
        std::string v = evaluate(*ins.expr);
        auto n = parseNumber(v);
        auto w = n ? wholeNumber(*n, act.numeric.digits) : std::nullopt;
        if (!w)
            fail(26, std::string("NUMERIC ") + what + " needs a whole number, found " + quote(v),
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
            fail(33, "NUMERIC FORM must be SCIENTIFIC or ENGINEERING, found " + quote(form),
                 ins.where);
    }
}

// TRACE is checked and remembered for TRACE(), never printed; a number (skip count) is
// accepted and forgotten.
void Interpreter::traceInstruction(const Instruction& ins, Activation& act) {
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
    if (!ok) fail(24, quote(setting) + " is not a TRACE setting", ins.where);
    if (!parseNumber(s)) act.trace = s.empty() ? "N" : s;
}

// PROCEDURE [EXPOSE names]: a pool of the routine's own, with the exposed names linked to
// the caller's variables; `(name)` exposes name and then every word of its value.
void Interpreter::procedureInstruction(const Instruction& ins, Activation& act) {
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
        forEachWordUpper(fetch(*n.ref), [&](const std::string& word) {
            if ((word[0] >= '0' && word[0] <= '9') || word[0] == '.' ||
                !std::all_of(word.begin(), word.end(), isSymbolChar))
                fail(20, quote(word) + " in the EXPOSE list is not a variable name", n.ref->where);
            expose(*symbolExpr(word, false, n.ref->where));
        });
    }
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
            fail(26, "a position in a template must be a whole number 0 or more, found " + quote(v),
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

} // namespace rs::rexx
