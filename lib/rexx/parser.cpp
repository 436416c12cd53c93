#include "rexx/errors.h"
#include "rexx/program.h"

#include <algorithm>
#include <initializer_list>

namespace rs::rexx {

namespace {

// Deeper nesting than this is certainly a mistake, and would exhaust the parser's stack.
constexpr int kMaxNesting = 200;

using Stops = std::initializer_list<std::string_view>;

bool isCondition(std::string_view s) {
    return s == "ERROR" || s == "FAILURE" || s == "HALT" || s == "NOVALUE" || s == "SYNTAX" ||
           s == "NOTREADY";
}

class Parser {
  public:
    explicit Parser(std::vector<Token> tokens) : t_(std::move(tokens)) {
        if (t_.empty() || t_.back().kind != TokenKind::EndOfClause) t_.push_back(Token{});
    }

    Program run() {
        skipClauseEnds();
        while (!atEof()) {
            statement();
            skipClauseEnds();
        }
        return std::move(prog_);
    }

  private:
    // ---- token access
    const Token& cur() const { return t_[std::min(pos_, t_.size() - 1)]; }
    const Token& peek(size_t ahead) const { return t_[std::min(pos_ + ahead, t_.size() - 1)]; }
    bool atEof() const { return pos_ >= t_.size(); }
    bool clauseEnd() const { return atEof() || cur().kind == TokenKind::EndOfClause; }
    void skipClauseEnds() {
        while (pos_ < t_.size() && t_[pos_].kind == TokenKind::EndOfClause) ++pos_;
    }
    static bool isWord(const Token& t, std::string_view w) {
        return t.kind == TokenKind::Symbol && t.text == w;
    }
    bool isOp(const Token& t, std::string_view op) const {
        return t.kind == TokenKind::Operator && t.text == op;
    }
    // A clause starting with `word` is that keyword instruction unless it is an assignment
    // or a label.
    bool startsWith(std::string_view word) const {
        if (!isWord(cur(), word)) return false;
        const Token& n = peek(1);
        return !(n.kind == TokenKind::Colon || isOp(n, "="));
    }
    std::string describe(const Token& t) const {
        switch (t.kind) {
        case TokenKind::String:
            return "'" + t.text + "'";
        case TokenKind::EndOfClause:
            return "end of clause";
        case TokenKind::Comma:
            return "','";
        case TokenKind::LeftParen:
            return "'('";
        case TokenKind::RightParen:
            return "')'";
        case TokenKind::Colon:
            return "':'";
        default:
            return t.text;
        }
    }
    void expectClauseEnd() {
        if (clauseEnd()) return;
        if (cur().kind == TokenKind::RightParen || cur().kind == TokenKind::Comma)
            fail(37, "unexpected " + describe(cur()), cur().where);
        fail(21, "unexpected " + describe(cur()), cur().where);
    }

    size_t emit(Instruction ins) {
        prog_.code.push_back(std::move(ins));
        return prog_.code.size() - 1;
    }
    Instruction& at(size_t i) { return prog_.code[i]; }

    struct NestingGuard {
        explicit NestingGuard(Parser& parser, const SourceLocation& where) : p(parser) {
            if (++p.nesting_ > kMaxNesting)
                fail(11, "instructions or expressions nested too deeply", where);
        }
        ~NestingGuard() { --p.nesting_; }
        Parser& p;
    };

    // ---- instructions
    void statement() {
        NestingGuard guard(*this, cur().where);
        const Token& first = cur();
        const Token& second = peek(1);
        Instruction ins;
        ins.where = first.where;
        if (first.kind == TokenKind::Symbol && second.kind == TokenKind::Colon) {
            ins.op = Op::Label;
            ins.name = first.text;
            prog_.labels.emplace(first.text, prog_.code.size());
            emit(std::move(ins));
            pos_ += 2;
            return;
        }
        if (first.kind == TokenKind::Symbol && isOp(second, "=")) {
            if (first.constantSymbol)
                fail(31, "cannot assign to the constant " + first.text, first.where);
            ins.op = Op::Assign;
            ins.target = symbolExpr(first.text, false, first.where);
            pos_ += 2;
            ins.expr = expression({});
            if (!ins.expr) ins.expr = literal("", cur().where);
            expectClauseEnd();
            emit(std::move(ins));
            return;
        }
        if (first.kind == TokenKind::Symbol && !first.constantSymbol && keyword(ins)) return;
        ins.op = Op::Command;
        ins.expr = expression({});
        if (!ins.expr) fail(35, "unexpected " + describe(cur()), cur().where);
        expectClauseEnd();
        emit(std::move(ins));
    }

    // Parses a keyword instruction; false when the clause does not start with a keyword.
    bool keyword(Instruction& ins) {
        const std::string w = cur().text;
        if (!startsWith(w)) return false;
        if (w == "THEN" || w == "ELSE") fail(8, w + " without a matching IF or WHEN", ins.where);
        if (w == "WHEN" || w == "OTHERWISE") fail(9, w + " outside a SELECT", ins.where);
        if (w == "END") fail(10, "END without a matching DO or SELECT", ins.where);
        if (w == "IF") return ifInstruction(ins), true;
        if (w == "DO") return doInstruction(ins), true;
        if (w == "SELECT") return selectInstruction(ins), true;
        if (w == "SAY" || w == "ECHO") return simple(ins, Op::Say), true;
        if (w == "NOP") return simple(ins, Op::Nop, false), true;
        if (w == "EXIT") return simple(ins, Op::Exit), true;
        if (w == "RETURN") return simple(ins, Op::Return), true;
        if (w == "INTERPRET") return simple(ins, Op::Interpret), true;
        if (w == "OPTIONS") return simple(ins, Op::Options), true;
        if (w == "PUSH") return simple(ins, Op::Push), true;
        if (w == "QUEUE") return simple(ins, Op::Queue), true;
        if (w == "CALL") return callInstruction(ins), true;
        if (w == "SIGNAL") return signalInstruction(ins), true;
        if (w == "LEAVE" || w == "ITERATE")
            return loopJump(ins, w == "LEAVE" ? Op::Leave : Op::Iterate), true;
        if (w == "PARSE" || w == "ARG" || w == "PULL") return parseInstruction(ins, w), true;
        if (w == "DROP") return names(ins, Op::Drop), true;
        if (w == "UPPER") return names(ins, Op::Upper), true;
        if (w == "PROCEDURE") return procedure(ins), true;
        if (w == "ADDRESS" || w == "SHELL") return address(ins), true;
        if (w == "NUMERIC") return numeric(ins), true;
        if (w == "TRACE") return trace(ins), true;
        return false;
    }

    void simple(Instruction& ins, Op op, bool takesExpression = true) {
        ++pos_;
        ins.op = op;
        if (takesExpression) ins.expr = expression({});
        if (op == Op::Interpret && !ins.expr) fail(35, "INTERPRET needs an expression", ins.where);
        expectClauseEnd();
        emit(std::move(ins));
    }

    // The one instruction after THEN, ELSE or WHEN ... THEN.
    // `owner` by value: it may point into prog_.code, which grows as the branch is parsed.
    void branch(const char* what, SourceLocation owner) {
        skipClauseEnds();
        if (atEof()) fail(14, std::string(what) + " is not followed by an instruction", owner);
        const Token& t = cur();
        if (t.kind == TokenKind::Symbol && peek(1).kind == TokenKind::Colon)
            fail(47, "a label cannot follow " + std::string(what), t.where);
        if (startsWith("END") || startsWith("WHEN") || startsWith("OTHERWISE"))
            fail(14, std::string(what) + " is not followed by an instruction", t.where);
        statement();
    }

    void ifInstruction(Instruction& ins) {
        ++pos_;
        ins.op = Op::If;
        ins.expr = expression({"THEN"});
        if (!ins.expr) fail(35, "IF needs a condition", cur().where);
        SourceLocation where = ins.where;
        size_t ifIndex = emit(std::move(ins));
        thenKeyword("IF", where);
        branch("THEN", where);
        size_t save = pos_;
        skipClauseEnds();
        if (!atEof() && startsWith("ELSE")) {
            Instruction e;
            e.op = Op::Else;
            e.where = cur().where;
            ++pos_;
            size_t elseIndex = emit(std::move(e));
            at(ifIndex).jump = elseIndex + 1;
            branch("ELSE", at(elseIndex).where);
            at(elseIndex).jump = prog_.code.size();
        } else {
            pos_ = save;
            at(ifIndex).jump = prog_.code.size();
        }
    }

    void thenKeyword(const char* owner, const SourceLocation& where) {
        skipClauseEnds();
        if (atEof()) fail(18, std::string(owner) + " has no THEN", where);
        if (!isWord(cur(), "THEN"))
            fail(18,
                 std::string(owner) + " condition must be followed by THEN, found " +
                     describe(cur()),
                 cur().where);
        ++pos_;
    }

    // Instructions up to the END that closes `owner`; returns with the cursor on END.
    void body(SourceLocation owner, const char* what) {
        for (;;) {
            skipClauseEnds();
            if (atEof()) fail(14, std::string(what) + " has no matching END", owner);
            if (startsWith("END")) return;
            statement();
        }
    }

    size_t endClause(size_t open) {
        Instruction end;
        end.op = Op::End;
        end.where = cur().where;
        ++pos_;
        if (cur().kind == TokenKind::Symbol) {
            end.name = cur().text;
            ++pos_;
        }
        const Instruction& o = at(open);
        if (!end.name.empty()) {
            if (o.op == Op::Select) fail(10, "END of a SELECT cannot name a variable", end.where);
            if (!o.target)
                fail(10, "END " + end.name + " closes a DO without a control variable", end.where);
            if (o.name != end.name)
                fail(10, "END " + end.name + " does not match DO " + o.name, end.where);
        }
        expectClauseEnd();
        end.jump = open;
        size_t e = emit(std::move(end));
        at(open).jump = e;
        return e;
    }

    void doInstruction(Instruction& ins) {
        ++pos_;
        ins.op = Op::Do;
        const Stops kAll = {"TO", "BY", "FOR", "WHILE", "UNTIL"};
        if (!clauseEnd()) {
            const Token& t = cur();
            if (t.kind == TokenKind::Symbol && isOp(peek(1), "=")) {
                if (t.constantSymbol)
                    fail(31, "the DO control variable cannot be " + t.text, t.where);
                ins.target = symbolExpr(t.text, false, t.where);
                ins.name = t.text;
                ins.repetitive = true;
                pos_ += 2;
                ins.expr = expression(kAll);
                if (!ins.expr) fail(35, "DO " + t.text + "= needs an initial value", cur().where);
                for (;;) {
                    std::string w = cur().kind == TokenKind::Symbol ? cur().text : "";
                    ExprPtr* slot = w == "TO"    ? &ins.doTo
                                    : w == "BY"  ? &ins.doBy
                                    : w == "FOR" ? &ins.doFor
                                                 : nullptr;
                    if (!slot) break;
                    if (*slot) fail(27, w + " appears twice", cur().where);
                    SourceLocation kw = cur().where;
                    ++pos_;
                    *slot = expression(kAll);
                    if (!*slot) fail(35, w + " needs an expression", kw);
                    ins.order.push_back(w[0]);
                }
            } else if (isWord(t, "FOREVER") &&
                       (peek(1).kind == TokenKind::EndOfClause || isWord(peek(1), "WHILE") ||
                        isWord(peek(1), "UNTIL"))) {
                ++pos_;
                ins.forever = true;
                ins.repetitive = true;
            } else if (!isWord(t, "WHILE") && !isWord(t, "UNTIL")) {
                ins.expr = expression({"WHILE", "UNTIL"});
                if (!ins.expr) fail(35, "unexpected " + describe(cur()), cur().where);
                ins.repetitive = true;
            }
            if (isWord(cur(), "WHILE") || isWord(cur(), "UNTIL")) {
                bool isWhile = cur().text == "WHILE";
                SourceLocation kw = cur().where;
                ++pos_;
                (isWhile ? ins.doWhile : ins.doUntil) = expression({"WHILE", "UNTIL"});
                if (!(isWhile ? ins.doWhile : ins.doUntil))
                    fail(35, std::string(isWhile ? "WHILE" : "UNTIL") + " needs a condition", kw);
                ins.repetitive = true;
            }
            if (!clauseEnd()) fail(27, "unexpected " + describe(cur()), cur().where);
        }
        size_t open = emit(std::move(ins));
        body(at(open).where, "DO");
        endClause(open);
    }

    void selectInstruction(Instruction& ins) {
        ++pos_;
        ins.op = Op::Select;
        expectClauseEnd();
        size_t open = emit(std::move(ins));
        skipClauseEnds();
        if (atEof()) fail(14, "SELECT has no matching END", at(open).where);
        if (!startsWith("WHEN"))
            fail(7, "SELECT must be followed by WHEN, found " + describe(cur()), cur().where);
        while (startsWith("WHEN")) {
            Instruction w;
            w.op = Op::When;
            w.where = cur().where;
            ++pos_;
            w.expr = expression({"THEN"});
            if (!w.expr) fail(35, "WHEN needs a condition", cur().where);
            SourceLocation where = w.where;
            size_t wi = emit(std::move(w));
            thenKeyword("WHEN", where);
            branch("THEN", where);
            at(wi).jump = prog_.code.size();
            skipClauseEnds();
            if (atEof()) fail(14, "SELECT has no matching END", at(open).where);
        }
        if (startsWith("OTHERWISE")) {
            Instruction o;
            o.op = Op::Otherwise;
            o.where = cur().where;
            ++pos_;
            emit(std::move(o));
            body(at(open).where, "SELECT");
        }
        if (!startsWith("END"))
            fail(7, "expected WHEN, OTHERWISE or END in SELECT, found " + describe(cur()),
                 cur().where);
        endClause(open);
    }

    void callInstruction(Instruction& ins) {
        ++pos_;
        const Token& t = cur();
        if ((isWord(t, "ON") || isWord(t, "OFF")) && peek(1).kind == TokenKind::Symbol &&
            isCondition(peek(1).text)) {
            conditionTrap(ins, isWord(t, "ON") ? Op::CallOn : Op::CallOff, true);
            return;
        }
        if (t.kind != TokenKind::Symbol && t.kind != TokenKind::String)
            fail(19, "CALL must be followed by a routine name, found " + describe(t), t.where);
        ins.op = Op::Call;
        ins.name = t.text;
        ins.target = std::make_unique<Expr>();
        ins.target->quotedName = t.kind == TokenKind::String;
        ++pos_;
        if (!clauseEnd()) {
            for (;;) {
                if (cur().kind == TokenKind::Comma)
                    ins.args.push_back(nullptr);
                else {
                    ExprPtr e = expression({});
                    if (!e) fail(35, "unexpected " + describe(cur()), cur().where);
                    ins.args.push_back(std::move(e));
                }
                if (cur().kind == TokenKind::Comma) {
                    ++pos_;
                    if (clauseEnd()) {
                        ins.args.push_back(nullptr);
                        break;
                    }
                    continue;
                }
                break;
            }
        }
        expectClauseEnd();
        emit(std::move(ins));
    }

    void conditionTrap(Instruction& ins, Op op, bool viaCall) {
        ++pos_;
        ins.op = op;
        const Token& c = cur();
        if (c.kind != TokenKind::Symbol)
            fail(25, "expected a condition name, found " + describe(c), c.where);
        if (!isCondition(c.text))
            fail(25,
                 c.text +
                     " is not a condition name (ERROR, FAILURE, HALT, NOVALUE, SYNTAX or NOTREADY)",
                 c.where);
        if (viaCall && (c.text == "NOVALUE" || c.text == "SYNTAX"))
            fail(25, "CALL ON cannot trap " + c.text + "; use SIGNAL ON", c.where);
        ins.name = c.text;
        ins.name2 = c.text;
        ++pos_;
        if ((op == Op::CallOn || op == Op::SignalOn) && isWord(cur(), "NAME")) {
            ++pos_;
            if (cur().kind != TokenKind::Symbol && cur().kind != TokenKind::String)
                fail(19, "NAME must be followed by a label, found " + describe(cur()), cur().where);
            ins.name2 = cur().text;
            ++pos_;
        }
        expectClauseEnd();
        emit(std::move(ins));
    }

    void signalInstruction(Instruction& ins) {
        ++pos_;
        const Token& t = cur();
        if (isWord(t, "ON") || isWord(t, "OFF")) {
            if (peek(1).kind == TokenKind::Symbol && peek(1).text != "NAME") {
                conditionTrap(ins, isWord(t, "ON") ? Op::SignalOn : Op::SignalOff, false);
                return;
            }
        }
        if (isWord(t, "VALUE") || t.kind == TokenKind::LeftParen || t.kind == TokenKind::Operator) {
            if (isWord(t, "VALUE")) ++pos_;
            ins.op = Op::SignalValue;
            ins.expr = expression({});
            if (!ins.expr) fail(35, "SIGNAL VALUE needs an expression", ins.where);
        } else if (t.kind == TokenKind::Symbol || t.kind == TokenKind::String) {
            ins.op = Op::Signal;
            ins.name = t.text;
            ++pos_;
        } else {
            fail(19, "SIGNAL must be followed by a label, found " + describe(t), t.where);
        }
        expectClauseEnd();
        emit(std::move(ins));
    }

    void loopJump(Instruction& ins, Op op) {
        ++pos_;
        ins.op = op;
        if (cur().kind == TokenKind::Symbol) {
            if (cur().constantSymbol) fail(20, cur().text + " is not a variable name", cur().where);
            ins.name = cur().text;
            ++pos_;
        }
        expectClauseEnd();
        emit(std::move(ins));
    }

    void parseInstruction(Instruction& ins, const std::string& word) {
        ++pos_;
        ins.op = Op::Parse;
        if (word == "ARG" || word == "PULL") {
            ins.upper = true;
            ins.source = word == "ARG" ? ParseSource::Arg : ParseSource::Pull;
        } else {
            if (isWord(cur(), "UPPER")) {
                ins.upper = true;
                ++pos_;
            }
            const Token& s = cur();
            std::string w = s.kind == TokenKind::Symbol ? s.text : "";
            if (w == "ARG")
                ins.source = ParseSource::Arg;
            else if (w == "PULL")
                ins.source = ParseSource::Pull;
            else if (w == "SOURCE")
                ins.source = ParseSource::Source;
            else if (w == "VERSION")
                ins.source = ParseSource::Version;
            else if (w == "NUMERIC")
                ins.source = ParseSource::Numeric;
            else if (w == "EXTERNAL")
                ins.source = ParseSource::External;
            else if (w == "VAR")
                ins.source = ParseSource::Var;
            else if (w == "VALUE")
                ins.source = ParseSource::Value;
            else if (w == "LINEIN")
                fail(25, "PARSE LINEIN reads a file, and a scene compiler reads no input", s.where);
            else
                fail(25,
                     "PARSE must be followed by ARG, PULL, SOURCE, VERSION, NUMERIC, EXTERNAL, VAR "
                     "or VALUE, found " +
                         describe(s),
                     s.where);
            ++pos_;
            if (ins.source == ParseSource::Var) {
                if (cur().kind != TokenKind::Symbol || cur().constantSymbol)
                    fail(20, "PARSE VAR must be followed by a variable name", cur().where);
                ins.target = symbolExpr(cur().text, false, cur().where);
                ++pos_;
            } else if (ins.source == ParseSource::Value) {
                ins.expr = expression({"WITH"});
                if (!isWord(cur(), "WITH")) fail(38, "PARSE VALUE needs WITH", cur().where);
                ++pos_;
            }
        }
        ins.parse = parseTemplate();
        expectClauseEnd();
        emit(std::move(ins));
    }

    Template parseTemplate() {
        Template tmpl(1);
        while (!clauseEnd()) {
            const Token& t = cur();
            TemplateItem item;
            item.where = t.where;
            if (t.kind == TokenKind::Comma) {
                tmpl.emplace_back();
                ++pos_;
                continue;
            }
            if (t.kind == TokenKind::Symbol) {
                if (t.text == ".") {
                    item.kind = TemplateKind::Target;
                } else if (t.constantSymbol) {
                    item.kind = TemplateKind::Absolute;
                    item.position = positionValue(t);
                } else {
                    item.kind = TemplateKind::Target;
                    item.target = symbolExpr(t.text, false, t.where);
                }
                ++pos_;
            } else if (t.kind == TokenKind::String) {
                item.kind = TemplateKind::Literal;
                item.text = t.text;
                ++pos_;
            } else if (t.kind == TokenKind::LeftParen) {
                item.kind = TemplateKind::VarPattern;
                item.target = parenName();
            } else if (t.kind == TokenKind::Operator &&
                       (t.text == "+" || t.text == "-" || t.text == "=")) {
                item.kind = t.text == "=" ? TemplateKind::Absolute : TemplateKind::Relative;
                item.negative = t.text == "-";
                ++pos_;
                const Token& v = cur();
                if (v.kind == TokenKind::LeftParen)
                    item.target = parenName();
                else if (v.kind == TokenKind::Symbol && v.constantSymbol) {
                    item.position = positionValue(v);
                    ++pos_;
                } else {
                    fail(38, t.text + " must be followed by a number or (name)", v.where);
                }
            } else {
                fail(38, "unexpected " + describe(t) + " in a template", t.where);
            }
            tmpl.back().push_back(std::move(item));
        }
        return tmpl;
    }

    int64_t positionValue(const Token& t) {
        int64_t v = 0;
        for (char c : t.text) {
            if (c < '0' || c > '9') fail(38, t.text + " is not a valid position", t.where);
            if (v > 1000000000) fail(38, t.text + " is too large a position", t.where);
            v = v * 10 + (c - '0');
        }
        return v;
    }

    ExprPtr parenName() {
        ++pos_; // (
        const Token& n = cur();
        if (n.kind != TokenKind::Symbol || n.constantSymbol)
            fail(19, "expected a variable name in parentheses, found " + describe(n), n.where);
        ExprPtr e = symbolExpr(n.text, false, n.where);
        ++pos_;
        if (cur().kind != TokenKind::RightParen)
            fail(46, "expected ')' after " + n.text, cur().where);
        ++pos_;
        return e;
    }

    void names(Instruction& ins, Op op) {
        ++pos_;
        ins.op = op;
        nameList(ins, op == Op::Upper ? "UPPER" : "DROP");
        expectClauseEnd();
        emit(std::move(ins));
    }

    void nameList(Instruction& ins, const std::string& what) {
        while (!clauseEnd()) {
            NameRef n;
            if (cur().kind == TokenKind::LeftParen) {
                if (what == "UPPER") fail(20, "UPPER takes variable names only", cur().where);
                n.indirect = true;
                n.ref = parenName();
            } else if (cur().kind == TokenKind::Symbol && !cur().constantSymbol) {
                n.ref = symbolExpr(cur().text, false, cur().where);
                ++pos_;
            } else {
                fail(20, what + " expects variable names, found " + describe(cur()), cur().where);
            }
            ins.names.push_back(std::move(n));
        }
    }

    void procedure(Instruction& ins) {
        ++pos_;
        ins.op = Op::Procedure;
        if (isWord(cur(), "EXPOSE")) {
            ++pos_;
            nameList(ins, "PROCEDURE EXPOSE");
        }
        expectClauseEnd();
        emit(std::move(ins));
    }

    void address(Instruction& ins) {
        ++pos_;
        const Token& t = cur();
        if (clauseEnd()) {
            ins.op = Op::AddressSwap;
        } else if (isWord(t, "VALUE") || t.kind == TokenKind::LeftParen) {
            if (isWord(t, "VALUE")) ++pos_;
            ins.op = Op::AddressValue;
            ins.expr = expression({});
            if (!ins.expr) fail(35, "ADDRESS VALUE needs an expression", ins.where);
        } else if (t.kind == TokenKind::Symbol || t.kind == TokenKind::String) {
            ins.name = t.text;
            ++pos_;
            if (clauseEnd()) {
                ins.op = Op::Address;
            } else {
                ins.op = Op::AddressCommand;
                ins.expr = expression({"WITH"});
                if (isWord(cur(), "WITH"))
                    fail(25,
                         "ADDRESS ... WITH redirects a command's input and output, which rsc does "
                         "not run",
                         cur().where);
                if (!ins.expr) fail(35, "unexpected " + describe(cur()), cur().where);
            }
        } else {
            fail(19, "ADDRESS must be followed by an environment name, found " + describe(t),
                 t.where);
        }
        expectClauseEnd();
        emit(std::move(ins));
    }

    void numeric(Instruction& ins) {
        ++pos_;
        ins.op = Op::Numeric;
        const Token& t = cur();
        std::string w = t.kind == TokenKind::Symbol ? t.text : "";
        if (w != "DIGITS" && w != "FUZZ" && w != "FORM")
            fail(25, "NUMERIC must be followed by DIGITS, FUZZ or FORM, found " + describe(t),
                 t.where);
        ins.name = w;
        ++pos_;
        if (w == "FORM") {
            if (isWord(cur(), "SCIENTIFIC") || isWord(cur(), "ENGINEERING")) {
                ins.name2 = cur().text;
                ++pos_;
            } else {
                if (isWord(cur(), "VALUE")) ++pos_;
                ins.expr = expression({});
                if (!ins.expr) ins.name2 = "SCIENTIFIC";
            }
        } else {
            ins.expr = expression({});
        }
        expectClauseEnd();
        emit(std::move(ins));
    }

    void trace(Instruction& ins) {
        ++pos_;
        ins.op = Op::Trace;
        const Token& t = cur();
        if (isWord(t, "VALUE")) {
            ++pos_;
            ins.expr = expression({});
        } else if (t.kind == TokenKind::Symbol || t.kind == TokenKind::String) {
            ins.expr = literal(t.text, t.where);
            ++pos_;
        } else if (isOp(t, "-") || isOp(t, "+")) {
            ins.expr = expression({});
        } else if (!clauseEnd()) {
            fail(24, "unexpected " + describe(t) + " after TRACE", t.where);
        }
        expectClauseEnd();
        emit(std::move(ins));
    }

    // ---- expressions
    static ExprPtr literal(std::string value, const SourceLocation& where) {
        auto e = std::make_unique<Expr>();
        e->kind = ExprKind::Literal;
        e->text = std::move(value);
        e->where = where;
        return e;
    }

    bool isStop(const Token& t) const {
        if (t.kind != TokenKind::Symbol || !stops_) return false;
        return std::find(stops_->begin(), stops_->end(), t.text) != stops_->end();
    }

    bool startsTerm(const Token& t) const {
        if (t.kind == TokenKind::Symbol) return !isStop(t);
        return t.kind == TokenKind::String || t.kind == TokenKind::LeftParen;
    }

    // An expression up to the clause end, a stop word outside parentheses, a ',' or ')'.
    // Null when there is no expression at all.
    ExprPtr expression(const Stops& stops) {
        const Stops* saved = stops_;
        stops_ = &stops;
        ExprPtr e;
        if (startsTerm(cur()) || cur().kind == TokenKind::Operator) e = orExpr();
        stops_ = saved;
        return e;
    }

    ExprPtr nested() {
        const Stops* saved = stops_;
        stops_ = nullptr;
        ExprPtr e = orExpr();
        stops_ = saved;
        return e;
    }

    ExprPtr binary(BinaryOp op, ExprPtr l, ExprPtr r, const SourceLocation& where) {
        auto e = std::make_unique<Expr>();
        e->kind = ExprKind::Binary;
        e->binary = op;
        e->where = where;
        e->operands.push_back(std::move(l));
        e->operands.push_back(std::move(r));
        return e;
    }

    ExprPtr orExpr() {
        ExprPtr l = andExpr();
        while (cur().kind == TokenKind::Operator && (cur().text == "|" || cur().text == "&&")) {
            BinaryOp op = cur().text == "|" ? BinaryOp::Or : BinaryOp::Xor;
            SourceLocation w = cur().where;
            ++pos_;
            l = binary(op, std::move(l), andExpr(), w);
        }
        return l;
    }

    ExprPtr andExpr() {
        ExprPtr l = compareExpr();
        while (isOp(cur(), "&")) {
            SourceLocation w = cur().where;
            ++pos_;
            l = binary(BinaryOp::And, std::move(l), compareExpr(), w);
        }
        return l;
    }

    static bool comparison(const std::string& s, BinaryOp& op) {
        static const std::pair<std::string_view, BinaryOp> kOps[] = {
            {"=", BinaryOp::Equal},
            {"\\=", BinaryOp::NotEqual},
            {"<>", BinaryOp::NotEqual},
            {"><", BinaryOp::NotEqual},
            {">", BinaryOp::Greater},
            {"<", BinaryOp::Less},
            {">=", BinaryOp::GreaterEqual},
            {"\\<", BinaryOp::GreaterEqual},
            {"<=", BinaryOp::LessEqual},
            {"\\>", BinaryOp::LessEqual},
            {"==", BinaryOp::StrictEqual},
            {"\\==", BinaryOp::StrictNotEqual},
            {">>", BinaryOp::StrictGreater},
            {"<<", BinaryOp::StrictLess},
            {">>=", BinaryOp::StrictGreaterEqual},
            {"\\<<", BinaryOp::StrictGreaterEqual},
            {"<<=", BinaryOp::StrictLessEqual},
            {"\\>>", BinaryOp::StrictLessEqual},
        };
        for (const auto& [text, o] : kOps)
            if (s == text) {
                op = o;
                return true;
            }
        return false;
    }

    ExprPtr compareExpr() {
        ExprPtr l = concatExpr();
        BinaryOp op;
        while (cur().kind == TokenKind::Operator && comparison(cur().text, op)) {
            SourceLocation w = cur().where;
            ++pos_;
            l = binary(op, std::move(l), concatExpr(), w);
        }
        return l;
    }

    ExprPtr concatExpr() {
        ExprPtr l = addExpr();
        for (;;) {
            if (isOp(cur(), "||")) {
                SourceLocation w = cur().where;
                ++pos_;
                l = binary(BinaryOp::Concat, std::move(l), addExpr(), w);
            } else if (startsTerm(cur()) || isOp(cur(), "\\")) {
                // `a \b` has no binary `\`, so it is a concatenation with a negation.
                BinaryOp op = cur().blankBefore ? BinaryOp::BlankConcat : BinaryOp::Concat;
                SourceLocation w = cur().where;
                l = binary(op, std::move(l), addExpr(), w);
            } else {
                return l;
            }
        }
    }

    ExprPtr addExpr() {
        ExprPtr l = mulExpr();
        while (isOp(cur(), "+") || isOp(cur(), "-")) {
            BinaryOp op = cur().text == "+" ? BinaryOp::Add : BinaryOp::Subtract;
            SourceLocation w = cur().where;
            ++pos_;
            l = binary(op, std::move(l), mulExpr(), w);
        }
        return l;
    }

    ExprPtr mulExpr() {
        ExprPtr l = powerExpr();
        for (;;) {
            const Token& t = cur();
            if (t.kind != TokenKind::Operator) return l;
            BinaryOp op;
            if (t.text == "*")
                op = BinaryOp::Multiply;
            else if (t.text == "/")
                op = BinaryOp::Divide;
            else if (t.text == "%")
                op = BinaryOp::IntegerDivide;
            else if (t.text == "//")
                op = BinaryOp::Remainder;
            else
                return l;
            SourceLocation w = t.where;
            ++pos_;
            l = binary(op, std::move(l), powerExpr(), w);
        }
    }

    ExprPtr powerExpr() {
        ExprPtr l = prefixExpr();
        while (isOp(cur(), "**")) {
            SourceLocation w = cur().where;
            ++pos_;
            l = binary(BinaryOp::Power, std::move(l), prefixExpr(), w);
        }
        return l;
    }

    ExprPtr prefixExpr() {
        const Token& t = cur();
        NestingGuard guard(*this, t.where);
        if (t.kind == TokenKind::Operator && (t.text == "\\" || t.text == "-" || t.text == "+")) {
            auto e = std::make_unique<Expr>();
            e->kind = ExprKind::Unary;
            e->unary = t.text == "\\"  ? UnaryOp::Not
                       : t.text == "-" ? UnaryOp::Minus
                                       : UnaryOp::Plus;
            e->where = t.where;
            ++pos_;
            e->operands.push_back(prefixExpr());
            return e;
        }
        return term();
    }

    ExprPtr term() {
        const Token& t = cur();
        if (t.kind == TokenKind::String || (t.kind == TokenKind::Symbol && !isStop(t))) {
            const Token& n = peek(1);
            if (n.kind == TokenKind::LeftParen && !n.blankBefore) return functionCall();
            ++pos_;
            if (t.kind == TokenKind::String) return literal(t.text, t.where);
            return symbolExpr(t.text, t.constantSymbol, t.where);
        }
        if (t.kind == TokenKind::LeftParen) {
            SourceLocation open = t.where;
            ++pos_;
            if (cur().kind == TokenKind::RightParen) fail(35, "empty parentheses", cur().where);
            ExprPtr e = nested();
            if (cur().kind != TokenKind::RightParen) {
                if (cur().kind == TokenKind::Comma)
                    fail(37, "unexpected ',' in parentheses", cur().where);
                fail(36, "no ')' for this '('", open);
            }
            ++pos_;
            return e;
        }
        if (t.kind == TokenKind::RightParen || t.kind == TokenKind::Comma)
            fail(37, "unexpected " + describe(t), t.where);
        if (t.kind == TokenKind::EndOfClause || isStop(t))
            fail(35, "an operator must be followed by a term", t.where);
        fail(35, "unexpected " + describe(t), t.where);
    }

    ExprPtr functionCall() {
        const Token& name = cur();
        auto e = std::make_unique<Expr>();
        e->kind = ExprKind::Function;
        e->text = name.text;
        e->quotedName = name.kind == TokenKind::String;
        e->where = name.where;
        SourceLocation open = peek(1).where;
        pos_ += 2;
        if (cur().kind == TokenKind::RightParen) {
            ++pos_;
            return e;
        }
        for (;;) {
            if (cur().kind == TokenKind::Comma || cur().kind == TokenKind::RightParen)
                e->operands.push_back(nullptr);
            else if (cur().kind == TokenKind::EndOfClause)
                fail(36, "no ')' for the arguments of " + e->text, open);
            else
                e->operands.push_back(nested());
            if (cur().kind == TokenKind::Comma) {
                ++pos_;
                continue;
            }
            if (cur().kind == TokenKind::RightParen) {
                ++pos_;
                return e;
            }
            fail(36, "no ')' for the arguments of " + e->text, open);
        }
    }

    std::vector<Token> t_;
    size_t pos_ = 0;
    Program prog_;
    const Stops* stops_ = nullptr;
    int nesting_ = 0;
};

} // namespace

ExprPtr symbolExpr(const std::string& name, bool constant, const SourceLocation& where) {
    auto e = std::make_unique<Expr>();
    e->where = where;
    size_t dot = name.find('.');
    if (constant || name.empty()) {
        e->kind = ExprKind::Literal;
        e->text = name;
        return e;
    }
    if (dot == std::string::npos) {
        e->kind = ExprKind::Variable;
        e->text = name;
        return e;
    }
    e->text = name.substr(0, dot + 1);
    if (dot + 1 == name.size()) {
        e->kind = ExprKind::Stem;
        return e;
    }
    e->kind = ExprKind::Compound;
    std::string_view rest = std::string_view(name).substr(dot + 1);
    for (;;) {
        size_t next = rest.find('.');
        std::string_view part = rest.substr(0, next);
        TailPart p;
        p.text = std::string(part);
        p.variable = !part.empty() && !(part[0] >= '0' && part[0] <= '9');
        e->tail.push_back(std::move(p));
        if (next == std::string_view::npos) break;
        rest = rest.substr(next + 1);
    }
    return e;
}

Program parseProgram(std::vector<Token> tokens) {
    return Parser(std::move(tokens)).run();
}

} // namespace rs::rexx
