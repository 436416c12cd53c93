// The helper every test reports a missing prerequisite through: a skip normally, a failure
// under CI=true.
#include "prerequisites.h"

#include <cstdlib>
#include <gtest/gtest-spi.h>
#include <gtest/gtest.h>
#include <optional>
#include <string>

namespace rs::test {
namespace {

// Sets CI for one scope and puts back what was there.
class ScopedCi {
  public:
    explicit ScopedCi(const char* value) {
        if (const char* old = std::getenv("CI")) old_ = old;
        if (value)
            ::setenv("CI", value, 1);
        else
            ::unsetenv("CI");
    }
    ~ScopedCi() {
        if (old_)
            ::setenv("CI", old_->c_str(), 1);
        else
            ::unsetenv("CI");
    }

  private:
    std::optional<std::string> old_;
};

TEST(Prerequisites, OnlyCiTrueMakesAMissingPrerequisiteFail) {
    for (const char* yes : {"true", "1", "TRUE"}) {
        ScopedCi ci(yes);
        EXPECT_TRUE(missingIsFailure()) << yes;
    }
    for (const char* no : {"false", "0", ""}) {
        ScopedCi ci(no);
        EXPECT_FALSE(missingIsFailure()) << no;
    }
    ScopedCi unset(nullptr);
    EXPECT_FALSE(missingIsFailure());
}

void needsSomethingMissing() {
    RS_SKIP_MISSING("the frobnicator at "
                    << "/nowhere");
}

TEST(Prerequisites, UnderCiTheSkipIsAFailureNamingWhatIsMissing) {
    ScopedCi ci("true");
    EXPECT_FATAL_FAILURE(needsSomethingMissing(),
                         "missing, and CI=true requires it: the frobnicator at /nowhere");
    EXPECT_NONFATAL_FAILURE(noteMissing("the frobnicator"),
                            "missing, and CI=true requires it: the frobnicator");
}

} // namespace
} // namespace rs::test
