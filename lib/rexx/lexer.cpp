#include "rexx/lexer.h"

#include "rexx/errors.h"

#include <array>
#include <cctype>

namespace rs::rexx {

namespace {

bool isOperatorChar(char c) {
    switch (c) {
    case '+':
    case '-':
    case '*':
    case '/':
    case '%':
    case '|':
    case '&':
    case '=':
    case '\\':
    case '~':
    case '<':
    case '>':
        return true;
    default:
        return false;
    }
}

constexpr std::array<std::string_view, 30> kOperators{"\\==", ">>=", "<<=", "\\>>", "\\<<", "**",
                                                      "//",   "||",  "&&",  "==",   "\\=",  ">>",
                                                      "<<",   ">=",  "<=",  "<>",   "><",   "\\>",
                                                      "\\<",  "\\",  "+",   "-",    "*",    "/",
                                                      "%",    "|",   "&",   "=",    ">",    "<"};

int hexValue(char c) {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
}

// Decodes the body of a hex ('...'x) or binary ('...'b) string. Blanks may only separate
// whole bytes (hex) or nibbles (binary); the first group may be short.
std::string decodeRadix(std::string_view body, bool binary, const SourceLocation& where) {
    const char* what = binary ? "binary" : "hexadecimal";
    size_t group = binary ? 4 : 2;
    if (!body.empty() &&
        (body.front() == ' ' || body.back() == ' ' || body.front() == '\t' || body.back() == '\t'))
        fail(15, std::string("blanks at the start or end of a ") + what + " string", where);
    std::string digits;
    size_t groupLen = 0;
    bool first = true;
    for (size_t i = 0; i <= body.size(); ++i) {
        char c = i < body.size() ? body[i] : ' ';
        if (c == ' ' || c == '\t') {
            if (i < body.size() && i > 0 && (body[i - 1] == ' ' || body[i - 1] == '\t')) continue;
            if (!first && groupLen % group != 0)
                fail(15,
                     std::string("blanks in a ") + what + " string must separate whole " +
                         (binary ? "groups of four digits" : "bytes"),
                     where);
            first = false;
            groupLen = 0;
            continue;
        }
        bool ok = binary ? (c == '0' || c == '1') : hexValue(c) >= 0;
        if (!ok)
            fail(15,
                 std::string("'") + c + "' is not a " + (binary ? "binary" : "hexadecimal") +
                     " digit",
                 where);
        digits.push_back(c);
        ++groupLen;
    }
    std::string out;
    if (binary) {
        while (digits.size() % 8 != 0) digits.insert(digits.begin(), '0');
        for (size_t i = 0; i < digits.size(); i += 8) {
            int v = 0;
            for (size_t j = 0; j < 8; ++j) v = v * 2 + (digits[i + j] - '0');
            out.push_back(static_cast<char>(v));
        }
    } else {
        if (digits.size() % 2 != 0) digits.insert(digits.begin(), '0');
        for (size_t i = 0; i < digits.size(); i += 2)
            out.push_back(static_cast<char>(hexValue(digits[i]) * 16 + hexValue(digits[i + 1])));
    }
    return out;
}

class Lexer {
  public:
    Lexer(const SourceFile* file, std::string_view text) : file_(file), text_(text) {}

    std::vector<Token> run() {
        while (pos_ < text_.size()) step();
        endClause(here(0));
        return std::move(tokens_);
    }

  private:
    SourceLocation here(uint32_t length) const {
        return SourceLocation{file_, line_, column_, length};
    }

    char peek(size_t ahead = 0) const {
        return pos_ + ahead < text_.size() ? text_[pos_ + ahead] : '\0';
    }

    void advance(size_t n = 1) {
        for (size_t i = 0; i < n && pos_ < text_.size(); ++i) {
            if (text_[pos_] == '\n') {
                ++line_;
                column_ = 1;
            } else {
                ++column_;
            }
            ++pos_;
        }
    }

    void push(Token t) {
        t.blankBefore = blank_;
        blank_ = false;
        tokens_.push_back(std::move(t));
    }

    void endClause(const SourceLocation& where) {
        blank_ = false;
        if (!tokens_.empty() && tokens_.back().kind == TokenKind::EndOfClause) return;
        if (tokens_.empty()) return;
        Token t;
        t.kind = TokenKind::EndOfClause;
        t.where = where;
        tokens_.push_back(std::move(t));
    }

    void skipComment() {
        SourceLocation start = here(2);
        int depth = 0;
        while (pos_ < text_.size()) {
            if (peek() == '/' && peek(1) == '*') {
                ++depth;
                advance(2);
            } else if (peek() == '*' && peek(1) == '/') {
                advance(2);
                if (--depth == 0) return;
            } else {
                advance();
            }
        }
        fail(6, "comment is not closed", start);
    }

    void step() {
        char c = peek();
        if (c == '\n') {
            // A comma that ends a line continues the clause on the next line.
            if (!tokens_.empty() && tokens_.back().kind == TokenKind::Comma && lastOnLine_) {
                tokens_.pop_back();
                advance();
                blank_ = true;
                return;
            }
            endClause(here(1));
            advance();
            return;
        }
        if (c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v') {
            blank_ = true;
            advance();
            return;
        }
        if (c == '/' && peek(1) == '*') {
            skipComment();
            return;
        }
        lastOnLine_ = false;
        if (c == ';') {
            endClause(here(1));
            advance();
            return;
        }
        if (c == '\'' || c == '"') {
            string();
            return;
        }
        if (isSymbolChar(c)) {
            symbol();
            return;
        }
        Token t;
        t.where = here(1);
        switch (c) {
        case '(':
            t.kind = TokenKind::LeftParen;
            break;
        case ')':
            t.kind = TokenKind::RightParen;
            break;
        case ',':
            t.kind = TokenKind::Comma;
            lastOnLine_ = true;
            break;
        case ':':
            t.kind = TokenKind::Colon;
            break;
        default:
            if (isOperatorChar(c)) {
                op();
                return;
            }
            fail(13, "character '" + printable(c) + "' is not allowed here", t.where);
        }
        t.text = std::string(1, c);
        advance();
        push(std::move(t));
    }

    static std::string printable(char c) {
        unsigned char u = static_cast<unsigned char>(c);
        if (u >= 32 && u < 127) return std::string(1, c);
        static const char* hex = "0123456789ABCDEF";
        return std::string("'") + hex[u >> 4] + hex[u & 15] + "'x";
    }

    void op() {
        SourceLocation start = here(1);
        for (std::string_view candidate : kOperators) {
            bool match = true;
            for (size_t i = 0; i < candidate.size(); ++i) {
                char s = peek(i);
                if (s == '~') s = '\\';
                if (s != candidate[i]) match = false;
            }
            if (match) {
                Token t;
                t.kind = TokenKind::Operator;
                t.text = std::string(candidate);
                start.length = static_cast<uint32_t>(candidate.size());
                t.where = start;
                advance(candidate.size());
                push(std::move(t));
                return;
            }
        }
        fail(13, "character '" + printable(peek()) + "' is not allowed here", start);
    }

    void string() {
        SourceLocation start = here(1);
        size_t startPos = pos_;
        char quote = peek();
        advance();
        std::string value;
        for (;;) {
            if (pos_ >= text_.size() || peek() == '\n')
                fail(6, std::string("string starting with ") + quote + " is not closed", start);
            char c = peek();
            if (c == quote) {
                if (peek(1) == quote) {
                    value.push_back(quote);
                    advance(2);
                    continue;
                }
                advance();
                break;
            }
            value.push_back(c);
            advance();
        }
        // 'hex'x and 'bits'b: the radix letter must not run on into a longer symbol.
        char r = peek();
        if ((r == 'x' || r == 'X' || r == 'b' || r == 'B') && !isSymbolChar(peek(1))) {
            bool binary = r == 'b' || r == 'B';
            advance();
            start.length = static_cast<uint32_t>(pos_ - startPos);
            value = decodeRadix(value, binary, start);
        }
        start.length = static_cast<uint32_t>(pos_ - startPos);
        Token t;
        t.kind = TokenKind::String;
        t.text = std::move(value);
        t.where = start;
        push(std::move(t));
    }

    void symbol() {
        SourceLocation start = here(1);
        size_t begin = pos_;
        bool constant = std::isdigit(static_cast<unsigned char>(peek())) || peek() == '.';
        while (isSymbolChar(peek())) {
            char c = peek();
            advance();
            // 1.5E+3 and 12e-4: the sign belongs to the number when what came before is a
            // plain decimal mantissa followed by E.
            if ((c == 'e' || c == 'E') && constant && (peek() == '+' || peek() == '-') &&
                std::isdigit(static_cast<unsigned char>(peek(1))) &&
                isMantissa(text_.substr(begin, pos_ - begin - 1))) {
                advance();
            }
        }
        Token t;
        t.kind = TokenKind::Symbol;
        std::string s(text_.substr(begin, pos_ - begin));
        for (char& ch : s) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
        t.text = std::move(s);
        t.constantSymbol = constant;
        start.length = static_cast<uint32_t>(pos_ - begin);
        t.where = start;
        push(std::move(t));
    }

    static bool isMantissa(std::string_view s) {
        bool digit = false, point = false;
        for (char c : s) {
            if (c >= '0' && c <= '9')
                digit = true;
            else if (c == '.' && !point)
                point = true;
            else
                return false;
        }
        return digit;
    }

    const SourceFile* file_;
    std::string_view text_;
    size_t pos_ = 0;
    uint32_t line_ = 1;
    uint32_t column_ = 1;
    bool blank_ = false;
    bool lastOnLine_ = false;
    std::vector<Token> tokens_;
};

} // namespace

bool isSymbolChar(char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '!' || c == '?' ||
           c == '_' || c == '@' || c == '#' || c == '$';
}

std::vector<Token> tokenize(const SourceFile* file, std::string_view text) {
    return Lexer(file, text).run();
}

} // namespace rs::rexx
