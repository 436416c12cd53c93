// rexx: splits REXX source text into tokens. Comments disappear, `;` and line ends become
// EndOfClause tokens (except after a continuation comma), and each token remembers whether
// blanks preceded it, since a blank between two terms is REXX's concatenation operator.
#pragma once

#include "base/source.h"

#include <string>
#include <string_view>
#include <vector>

namespace rs::rexx {

enum class TokenKind { Symbol, String, Operator, LeftParen, RightParen, Comma, Colon, EndOfClause };

struct Token {
    TokenKind kind = TokenKind::EndOfClause;
    // Symbol: the name in upper case. String: its value (hex and binary strings decoded).
    // Operator: the operator with `~` spelled `\` ("\=", "**", "||", ...).
    std::string text;
    SourceLocation where;
    bool blankBefore = false;
    // A symbol that starts with a digit or a period: a constant, never a variable.
    bool constantSymbol = false;
};

// Tokens of a whole program; ends with an EndOfClause token. Throws RexxError 6 (unclosed
// comment or string), 13 (invalid character) or 15 (invalid hex/binary string).
std::vector<Token> tokenize(const SourceFile* file, std::string_view text);

bool isSymbolChar(char c);

} // namespace rs::rexx
