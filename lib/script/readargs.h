// script: RayStorm's argument syntax, the AmigaDOS ReadArgs rules (docs/language.md,
// "Arguments (ReadArgs rules)"). A command string is split into items; the items are matched
// against the command's template ("POS/A,COLOR,SIZE,SHADOW/S,..."): keywords anywhere
// (`KEY value`, `KEY=value`), switches, the rest positional in template order. Value formats
// (vectors, colours, numbers) are read by the typed accessors.
#pragma once

#include "base/numbers.h"

#include <cstdint>
#include <glm/vec3.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace rs {

// An item of a command string; offset and length locate it in the string.
struct ArgItem {
    std::string text; // quotes removed
    uint32_t offset = 0;
    uint32_t length = 0;
    bool quoted = false;
};

// A problem with a command's arguments: its RayStorm number (err::kSyntax where RayStorm
// had none) and the part of the command string it is about.
struct ArgError {
    std::string message;
    int code = 0;
    uint32_t offset = 0;
    uint32_t length = 0;
};

// Splits a command string into items. Blanks separate items; "..." is one item (`*"` is a
// quote inside it, `**` a star); <...> and [...] are one item even with blanks inside.
std::variant<std::vector<ArgItem>, ArgError> splitItems(std::string_view text);

enum class ArgKind { Value, Number, Switch, Multiple };

struct ArgSpec {
    std::string name;
    ArgKind kind = ArgKind::Value;
    bool required = false;
};

// A template such as "RESX/N/A,RESY/N/A,COLORS/N".
using Template = std::vector<ArgSpec>;
Template parseTemplate(std::string_view text);

// The arguments of one command after matching its template.
class Arguments {
  public:
    Arguments(const Template& tmpl, std::vector<std::optional<ArgItem>> values,
              std::vector<ArgItem> multiple, std::vector<bool> switches);

    bool has(std::string_view name) const;
    bool flag(std::string_view name) const; // a switch
    const ArgItem* item(std::string_view name) const;
    const std::vector<ArgItem>& multiple() const { return multiple_; }

    // Typed values; each reports a bad format as an ArgError located at the item.
    using Result = std::optional<ArgError>;
    Result text(std::string_view name, std::string& out) const;
    Result integer(std::string_view name, int64_t& out) const;
    Result real(std::string_view name, float& out) const;
    Result vector(std::string_view name, glm::vec3& out) const;
    // [r,g,b] or <r,g,b> with integer components (fractions are truncated, as RayStorm
    // read them), returned divided by 255.
    Result color(std::string_view name, glm::vec3& out) const;

  private:
    int index(std::string_view name) const;
    const Template& template_;
    std::vector<std::optional<ArgItem>> values_;
    std::vector<ArgItem> multiple_;
    std::vector<bool> switches_;
};

// Matches items (without the command word) against a template. `end` is the length of the
// command string, where an error about a missing argument points.
std::variant<Arguments, ArgError> matchTemplate(const Template& tmpl,
                                                const std::vector<ArgItem>& items, uint32_t end);

} // namespace rs
