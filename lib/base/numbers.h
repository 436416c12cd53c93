// base: the number formats of scene text and of the tools' command lines, shared by the script
// front ends and rsrun: decimal only (no hex, no "inf" or "nan"), the whole text or nothing.
#pragma once

#include <cstdint>
#include <string_view>

namespace rs {

// An optional sign, digits with an optional point, an optional exponent; finite as a float.
bool parseReal(std::string_view text, float& out);
// An optional sign and digits, within int64_t.
bool parseInteger(std::string_view text, int64_t& out);

} // namespace rs
