// texture: private helper for the case-insensitive keyword and file-name matches of
// texture.cpp and brush.cpp (script keywords and AmigaDOS names are case-insensitive).
#pragma once

#include <algorithm>
#include <string_view>

namespace rs::texture::detail {

constexpr char asciiLower(char c) {
    return c >= 'A' && c <= 'Z' ? static_cast<char>(c - 'A' + 'a') : c;
}

constexpr bool equalsIgnoringCase(std::string_view a, std::string_view b) {
    return std::equal(a.begin(), a.end(), b.begin(), b.end(),
                      [](char x, char y) { return asciiLower(x) == asciiLower(y); });
}

} // namespace rs::texture::detail
