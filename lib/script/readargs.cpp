#include "script/readargs.h"

#include "base/diagnostics.h"
#include "base/error_codes.h"

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <limits>

namespace rs {

namespace {

bool isBlank(char c) {
    return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f';
}

bool equalsIgnoreCase(std::string_view a, std::string_view b) {
    if (a.size() != b.size()) return false;
    for (size_t i = 0; i < a.size(); ++i)
        if (std::toupper(static_cast<unsigned char>(a[i])) !=
            std::toupper(static_cast<unsigned char>(b[i])))
            return false;
    return true;
}

ArgError makeArgError(std::string message, const ArgItem& at, int code = err::kSyntax) {
    return ArgError{std::move(message), code, at.offset, at.length};
}

// Splits "a,b,c" at commas; returns false unless there are exactly `count` parts.
bool splitComponents(std::string_view body, size_t count, std::vector<std::string_view>& parts) {
    parts.clear();
    size_t start = 0;
    for (size_t i = 0; i <= body.size(); ++i) {
        if (i == body.size() || body[i] == ',') {
            std::string_view p = body.substr(start, i - start);
            while (!p.empty() && isBlank(p.front())) p.remove_prefix(1);
            while (!p.empty() && isBlank(p.back())) p.remove_suffix(1);
            parts.push_back(p);
            start = i + 1;
        }
    }
    return parts.size() == count;
}

} // namespace

std::variant<std::vector<ArgItem>, ArgError> splitItems(std::string_view text) {
    std::vector<ArgItem> items;
    size_t i = 0, n = text.size();
    while (true) {
        while (i < n && isBlank(text[i])) ++i;
        if (i >= n) break;
        ArgItem item;
        item.offset = static_cast<uint32_t>(i);
        if (text[i] == '"') {
            item.quoted = true;
            ++i;
            bool closed = false;
            while (i < n) {
                char c = text[i];
                if (c == '*' && i + 1 < n) {
                    char e = text[i + 1];
                    if (e == '"' || e == '*') {
                        item.text += e;
                        i += 2;
                        continue;
                    }
                    if (e == 'n' || e == 'N') {
                        item.text += '\n';
                        i += 2;
                        continue;
                    }
                }
                if (c == '"') {
                    closed = true;
                    ++i;
                    break;
                }
                item.text += c;
                ++i;
            }
            if (!closed) {
                return ArgError{"unterminated quoted item", err::kSyntax, item.offset,
                                static_cast<uint32_t>(n - item.offset)};
            }
        } else {
            // An unquoted item ends at a blank, except inside <...> or [...] that starts the
            // item or its value after '=' (so `POS=<1, 2, 3>` is one item).
            bool valueStart = true;
            while (i < n && !isBlank(text[i])) {
                char c = text[i];
                if (valueStart && (c == '<' || c == '[')) {
                    char close = c == '<' ? '>' : ']';
                    size_t end = text.find(close, i);
                    if (end == std::string_view::npos) {
                        return ArgError{std::string("missing '") + close + "'",
                                        c == '<' ? err::kVector : err::kColor,
                                        static_cast<uint32_t>(i), static_cast<uint32_t>(n - i)};
                    }
                    item.text.append(text.substr(i, end + 1 - i));
                    i = end + 1;
                    valueStart = false;
                    continue;
                }
                if (c == '"' && !item.text.empty() && item.text.back() == '=') {
                    size_t end = text.find('"', i + 1);
                    if (end == std::string_view::npos) {
                        return ArgError{"unterminated quoted item", err::kSyntax,
                                        static_cast<uint32_t>(i), static_cast<uint32_t>(n - i)};
                    }
                    item.text.append(text.substr(i + 1, end - i - 1));
                    i = end + 1;
                    valueStart = false;
                    continue;
                }
                item.text += c;
                valueStart = c == '=';
                ++i;
            }
        }
        item.length = static_cast<uint32_t>(i - item.offset);
        items.push_back(std::move(item));
    }
    return items;
}

Template parseTemplate(std::string_view text) {
    Template t;
    size_t start = 0;
    while (start <= text.size()) {
        size_t comma = text.find(',', start);
        if (comma == std::string_view::npos) comma = text.size();
        std::string_view part = text.substr(start, comma - start);
        if (!part.empty()) {
            ArgSpec spec;
            size_t slash = part.find('/');
            spec.name = std::string(part.substr(0, slash));
            while (slash != std::string_view::npos && slash + 1 < part.size()) {
                char f =
                    static_cast<char>(std::toupper(static_cast<unsigned char>(part[slash + 1])));
                if (f == 'A') spec.required = true;
                if (f == 'N') spec.kind = ArgKind::Number;
                if (f == 'S') spec.kind = ArgKind::Switch;
                if (f == 'M') spec.kind = ArgKind::Multiple;
                slash = part.find('/', slash + 1);
            }
            t.push_back(std::move(spec));
        }
        start = comma + 1;
    }
    return t;
}

Arguments::Arguments(const Template& tmpl, std::vector<std::optional<ArgItem>> values,
                     std::vector<ArgItem> multiple, std::vector<bool> switches)
    : template_(tmpl), values_(std::move(values)), multiple_(std::move(multiple)),
      switches_(std::move(switches)) {}

int Arguments::index(std::string_view name) const {
    for (size_t i = 0; i < template_.size(); ++i)
        if (equalsIgnoreCase(template_[i].name, name)) return static_cast<int>(i);
    return -1;
}

bool Arguments::has(std::string_view name) const {
    int i = index(name);
    if (i < 0) return false;
    if (template_[i].kind == ArgKind::Switch) return switches_[i];
    if (template_[i].kind == ArgKind::Multiple) return !multiple_.empty();
    return values_[i].has_value();
}

bool Arguments::flag(std::string_view name) const {
    int i = index(name);
    return i >= 0 && switches_[i];
}

const ArgItem* Arguments::item(std::string_view name) const {
    int i = index(name);
    if (i < 0 || !values_[i]) return nullptr;
    return &*values_[i];
}

Arguments::Result Arguments::text(std::string_view name, std::string& out) const {
    if (const ArgItem* it = item(name)) out = it->text;
    return std::nullopt;
}

Arguments::Result Arguments::integer(std::string_view name, int64_t& out) const {
    const ArgItem* it = item(name);
    if (!it) return std::nullopt;
    if (!parseInteger(it->text, out))
        return makeArgError(std::string(name) + " must be an integer, not " + quote(it->text), *it);
    return std::nullopt;
}

Arguments::Result Arguments::real(std::string_view name, float& out) const {
    const ArgItem* it = item(name);
    if (!it) return std::nullopt;
    if (!parseReal(it->text, out))
        return makeArgError(std::string(name) + " must be a number, not " + quote(it->text), *it);
    return std::nullopt;
}

Arguments::Result Arguments::vector(std::string_view name, glm::vec3& out) const {
    const ArgItem* it = item(name);
    if (!it) return std::nullopt;
    std::string_view t = it->text;
    std::vector<std::string_view> parts;
    auto bad = [&] {
        return makeArgError(std::string(name) + ": invalid vector " + quote(it->text) +
                                " (write <x,y,z>)",
                            *it, err::kVector);
    };
    if (t.size() < 2 || t.front() != '<' || t.back() != '>') return bad();
    if (!splitComponents(t.substr(1, t.size() - 2), 3, parts)) return bad();
    for (int k = 0; k < 3; ++k)
        if (!parseReal(parts[k], out[k])) return bad();
    return std::nullopt;
}

Arguments::Result Arguments::color(std::string_view name, glm::vec3& out) const {
    const ArgItem* it = item(name);
    if (!it) return std::nullopt;
    std::string_view t = it->text;
    std::vector<std::string_view> parts;
    auto bad = [&] {
        return makeArgError(std::string(name) + ": invalid colour " + quote(it->text) +
                                " (write [r,g,b] with integers, e.g. [255,128,0])",
                            *it, err::kColor);
    };
    bool brackets = t.size() >= 2 && t.front() == '[' && t.back() == ']';
    bool angles = t.size() >= 2 && t.front() == '<' && t.back() == '>';
    if (!brackets && !angles) return bad();
    if (!splitComponents(t.substr(1, t.size() - 2), 3, parts)) return bad();
    for (int k = 0; k < 3; ++k) {
        float v;
        if (!parseReal(parts[k], v)) return bad();
        out[k] = static_cast<float>(std::trunc(v)) / 255.0f;
    }
    return std::nullopt;
}

std::variant<Arguments, ArgError> matchTemplate(const Template& tmpl,
                                                const std::vector<ArgItem>& items, uint32_t end) {
    std::vector<std::optional<ArgItem>> values(tmpl.size());
    std::vector<bool> switches(tmpl.size(), false);
    std::vector<ArgItem> multiple;
    auto keywordIndex = [&](std::string_view word) -> int {
        for (size_t k = 0; k < tmpl.size(); ++k)
            if (equalsIgnoreCase(tmpl[k].name, word)) return static_cast<int>(k);
        return -1;
    };

    std::vector<const ArgItem*> positional;
    for (size_t i = 0; i < items.size(); ++i) {
        const ArgItem& it = items[i];
        if (!it.quoted) {
            int k = keywordIndex(it.text);
            if (k >= 0) {
                const ArgSpec& spec = tmpl[k];
                if (spec.kind == ArgKind::Switch) {
                    switches[k] = true;
                    continue;
                }
                if (i + 1 >= items.size())
                    return makeArgError("keyword " + spec.name + " needs a value", it);
                if (spec.kind == ArgKind::Multiple) {
                    multiple.push_back(items[++i]);
                    continue;
                }
                values[k] = items[++i];
                continue;
            }
            size_t eq = it.text.find('=');
            if (eq != std::string::npos && eq > 0) {
                k = keywordIndex(std::string_view(it.text).substr(0, eq));
                if (k >= 0) {
                    const ArgSpec& spec = tmpl[k];
                    if (spec.kind == ArgKind::Switch)
                        return makeArgError("switch " + spec.name + " takes no value", it);
                    ArgItem value = it;
                    value.text = it.text.substr(eq + 1);
                    value.offset = it.offset + static_cast<uint32_t>(eq) + 1;
                    value.length =
                        it.length > eq + 1 ? it.length - static_cast<uint32_t>(eq) - 1 : 0;
                    if (value.text.empty())
                        return makeArgError("keyword " + spec.name + " needs a value", it);
                    if (spec.kind == ArgKind::Multiple)
                        multiple.push_back(std::move(value));
                    else
                        values[k] = std::move(value);
                    continue;
                }
            }
        }
        positional.push_back(&it);
    }

    // Positional items fill the arguments not yet given, in template order; a multiple
    // argument takes every item left once it is reached.
    size_t next = 0;
    for (const ArgItem* it : positional) {
        while (next < tmpl.size() &&
               (tmpl[next].kind == ArgKind::Switch ||
                (tmpl[next].kind != ArgKind::Multiple && values[next].has_value())))
            ++next;
        if (next >= tmpl.size())
            return makeArgError("too many arguments at " + quote(it->text), *it);
        if (tmpl[next].kind == ArgKind::Multiple) {
            multiple.push_back(*it);
            continue;
        }
        values[next] = *it;
        ++next;
    }

    for (size_t k = 0; k < tmpl.size(); ++k) {
        if (!tmpl[k].required) continue;
        bool given = tmpl[k].kind == ArgKind::Multiple ? !multiple.empty() : values[k].has_value();
        if (!given)
            return ArgError{"missing required argument " + tmpl[k].name, err::kSyntax, end, 1};
    }
    return Arguments(tmpl, std::move(values), std::move(multiple), std::move(switches));
}

} // namespace rs
