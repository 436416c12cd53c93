// tests/image: what every decoder owes a bad input: an error whose message starts with the
// input's name, or a well formed image within the pixel limit. Never a crash or a hang.
#pragma once

#include "image/image.h"

#include <gtest/gtest.h>
#include <string>

namespace rs::test {

inline void expectCleanResult(const Expected<Image>& result, const std::string& name) {
    if (result.ok()) {
        EXPECT_TRUE(checkImage(*result).ok());
        EXPECT_LE(uint64_t{result->width} * result->height, kMaxImagePixels);
    } else {
        EXPECT_FALSE(result.error().message.empty());
        EXPECT_EQ(result.error().message.rfind(name, 0), 0u) << result.error().message;
    }
}

} // namespace rs::test
