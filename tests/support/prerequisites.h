// Tests that need something from outside the repository (Regina REXX, netpbm, lib3ds, the
// shared reference directory) report it missing through these helpers, and only these: a
// visible skip (or a visible note, for a part of a test) on a developer's machine, and a
// failure when the environment has CI=true, so CI never passes a test that did not run.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <gtest/gtest.h>
#include <string>
#include <string_view>

namespace rs::test {

// True when the environment has CI=true (or CI=1): a missing prerequisite is then a failure.
inline bool missingIsFailure() {
    const char* ci = std::getenv("CI");
    if (!ci) return false;
    std::string_view v(ci);
    return v == "true" || v == "TRUE" || v == "True" || v == "1";
}

// For a part of a test that cannot run (one of several directories is absent): a note on
// stdout and the test goes on, or, under CI=true, a non-fatal failure.
inline void noteMissing(const std::string& what) {
    if (missingIsFailure())
        ADD_FAILURE() << "missing, and CI=true requires it: " << what;
    else
        std::printf("[ MISSING  ] %s\n", what.c_str());
}

} // namespace rs::test

// Skips the current test because `what` (streamable: RS_SKIP_MISSING("x " << dir)) is missing,
// or fails it under CI=true. Like GTEST_SKIP it returns from the calling function, so use it in
// the test body or in a void helper whose caller checks HasFatalFailure or IsSkipped.
#define RS_SKIP_MISSING(what)                                                                      \
    do {                                                                                           \
        if (::rs::test::missingIsFailure())                                                        \
            GTEST_FAIL() << "missing, and CI=true requires it: " << what;                          \
        else                                                                                       \
            GTEST_SKIP() << what;                                                                  \
    } while (false)
