// For test programs that CTest runs whole (add_test, not gtest_discover_tests): GoogleTest exits 0
// when tests skip, so CTest would count a run whose GL tests all skipped (no headless context) as
// passed. Included once per program, this prints kSkipMarker at the end when some test skipped and
// none failed; the CMake side sets SKIP_REGULAR_EXPRESSION to it, so the run shows as skipped. A
// failure anywhere prints nothing: the run then fails as before (CTest's skip regex wins over the
// exit code, so it must never match a failing run). On CI the context tests FAIL instead of
// skipping (SLERPVIZ_REQUIRE_GL), so CI stays red without a context.
#pragma once

#include <gtest/gtest.h>

#include <cstdio>

namespace slerpviz::test {

inline constexpr const char* kSkipMarker = "SLERPVIZ_TESTS_SKIPPED";

class SkipReport : public ::testing::EmptyTestEventListener {
    void OnTestProgramEnd(const ::testing::UnitTest& u) override {
        if (!u.Failed() && u.skipped_test_count() > 0)
            std::printf("%s: %d of %d tests skipped, none failed\n", kSkipMarker, u.skipped_test_count(),
                        u.test_to_run_count());
        std::fflush(stdout);
    }
};

// Registered before main (gtest_main's InitGoogleTest keeps listeners appended before it).
inline const bool kSkipReportInstalled = [] {
    ::testing::UnitTest::GetInstance()->listeners().Append(new SkipReport);
    return true;
}();

} // namespace slerpviz::test
