// The tests' main: GoogleTest as usual, with skips reported per test. One
// ctest entry runs a whole binary, so a skipped test (a missing package, a
// missing backend) must not hide the others: the run passes when some test
// ran and passed, and every skipped test is named with its reason. Only a
// run in which every test that ran was skipped, so nothing was checked,
// exits 77, which ctest reports as "Skipped" (SKIP_RETURN_CODE 77). A
// failure still exits 1.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <vector>

namespace {

// The reason a result was skipped: the messages of its skip parts, on one line.
std::string skipReason(const ::testing::TestResult& r) {
    std::string out;
    for (int i = 0; i < r.total_part_count(); ++i) {
        const ::testing::TestPartResult& part = r.GetTestPartResult(i);
        if (!part.skipped()) continue;
        std::string m = part.message();
        for (char& c : m)
            if (c == '\n' || c == '\r') c = ' ';
        while (!m.empty() && m.back() == ' ') m.pop_back();
        if (m.empty()) continue;
        if (!out.empty()) out += "; ";
        out += m;
    }
    return out;
}

class SkipReport : public ::testing::EmptyTestEventListener {
public:
    void OnTestEnd(const ::testing::TestInfo& info) override {
        const ::testing::TestResult* r = info.result();
        if (!r) return;
        if (!r->Skipped()) {
            ++checked;
            return;
        }
        std::string reason = skipReason(*r);
        // Skipped by the suite's set-up: the reason is the suite's.
        if (reason.empty() && info.test_suite_name())
            if (const ::testing::TestSuite* s = ::testing::UnitTest::GetInstance()->current_test_suite())
                reason = skipReason(s->ad_hoc_test_result());
        skipped.push_back({std::string(info.test_suite_name()) + "." + info.name(),
                           reason.empty() ? "no reason given" : reason});
    }
    struct Skip {
        std::string test, reason;
    };
    std::vector<Skip> skipped;
    int checked = 0;  // tests that ran and were not skipped
};

}  // namespace

int main(int argc, char** argv) {
    ::testing::InitGoogleTest(&argc, argv);
    auto* report = new SkipReport;
    ::testing::UnitTest::GetInstance()->listeners().Append(report);
    const int rc = RUN_ALL_TESTS();
    if (GTEST_FLAG_GET(list_tests)) return rc;
    for (const SkipReport::Skip& s : report->skipped)
        std::printf("SKIPPED TEST: %s: %s\n", s.test.c_str(), s.reason.c_str());
    if (rc != 0) return rc;
    if (report->checked == 0) {
        std::printf("SKIPPED BINARY: no test was checked (%zu ran, all skipped): reported to ctest as skipped\n",
                    report->skipped.size());
        return 77;
    }
    if (!report->skipped.empty())
        std::printf("PASSED WITH SKIPS: %d test(s) passed, %zu skipped (named above)\n", report->checked,
                    report->skipped.size());
    return 0;
}
