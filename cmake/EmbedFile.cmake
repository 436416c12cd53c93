# Writes OUTPUT, a C++ file defining `extern const std::span<const unsigned char> SYMBOL`
# with the bytes of INPUT.
file(READ "${INPUT}" hex HEX)
string(LENGTH "${hex}" len)
math(EXPR count "${len} / 2")
string(REGEX REPLACE "([0-9a-f][0-9a-f])" "0x\\1," bytes "${hex}")
string(REGEX REPLACE "(0x..,0x..,0x..,0x..,0x..,0x..,0x..,0x..,0x..,0x..,0x..,0x..,)" "\\1\n" bytes "${bytes}")
file(WRITE "${OUTPUT}" "// Generated from ${INPUT}; do not edit.\n#include <span>\nnamespace rs {\nnamespace {\nconst unsigned char data[${count}] = {\n${bytes}};\n}\nextern const std::span<const unsigned char> ${SYMBOL}(data, ${count});\n}\n")
