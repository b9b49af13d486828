// The tests' main: GoogleTest as usual, but a run in which nothing failed
// and some test was skipped (a missing package, a missing backend) exits
// with 77, which ctest reports as "Skipped" instead of "Passed" (the tests
// set SKIP_RETURN_CODE 77). A failure still exits 1.
#include <gtest/gtest.h>

namespace {

class SkipCounter : public ::testing::EmptyTestEventListener {
public:
    void OnTestEnd(const ::testing::TestInfo& info) override {
        if (info.result() && info.result()->Skipped()) ++skipped;
    }
    int skipped = 0;
};

}  // namespace

int main(int argc, char** argv) {
    ::testing::InitGoogleTest(&argc, argv);
    auto* counter = new SkipCounter;
    ::testing::UnitTest::GetInstance()->listeners().Append(counter);
    int rc = RUN_ALL_TESTS();
    if (rc == 0 && counter->skipped > 0) {
        std::printf("%d test(s) skipped: reported to ctest as skipped\n", counter->skipped);
        return 77;
    }
    return rc;
}
