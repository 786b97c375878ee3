// fromCharsByStrtod (the web build's number reader) against std::from_chars (the desktop's), on
// the text forms users type and on random doubles written at full precision.
#include "core/parse_number.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>
#include <string>

namespace slerpviz {
namespace {

struct Parsed {
    std::errc ec;
    size_t used;
    double value;
};

Parsed byFromChars(const std::string& s) {
    double v = -12345.0;
    const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    return {ec, size_t(ptr - s.data()), v};
}

Parsed byStrtod(const std::string& s) {
    double v = -12345.0;
    const auto [ptr, ec] = fromCharsByStrtod(s.data(), s.data() + s.size(), v);
    return {ec, size_t(ptr - s.data()), v};
}

void expectSame(const std::string& s) {
    const Parsed a = byFromChars(s), b = byStrtod(s);
    EXPECT_EQ(int(a.ec), int(b.ec)) << '"' << s << '"';
    if (a.ec == std::errc::invalid_argument) return; // ptr is first for both, value untouched
    EXPECT_EQ(a.used, b.used) << '"' << s << '"';
    if (a.ec == std::errc()) {
        if (std::isnan(a.value)) EXPECT_TRUE(std::isnan(b.value)) << '"' << s << '"';
        else EXPECT_EQ(std::memcmp(&a.value, &b.value, sizeof a.value), 0) << '"' << s << '"';
    }
}

TEST(ParseNumber, StrtodFollowsFromCharsOnTypedForms) {
    for (const char* s :
         {"0", "-0", "1", "90", "-90", "0.5", ".5", "-.5", "5.", "1e3", "1E-3", "1e", "1e+", "1.5e+2x",
          "+1", " 1", "\t1", "-", "", "x", "e5", "0x10", "-0x1p3", "0X1", "1,2,3", "30@", "inf",
          "-inf", "infinity", "nan", "NaN", "1e400", "-1e400", "1e-400", "12abc", "3.14159265358979323846",
          "00012", "1_000", "1..2", "4.9e-324", "2.2250738585072014e-308", "1.7976931348623157e308"})
        expectSame(s);
}

TEST(ParseNumber, StrtodReadsRandomDoublesBitForBit) {
    std::mt19937_64 rng(20261217);
    std::uniform_int_distribution<int> exponent(-300, 300);
    std::uniform_real_distribution<double> mantissa(-10.0, 10.0);
    char buf[64];
    for (int i = 0; i < 20000; ++i) {
        const double d = std::ldexp(mantissa(rng), exponent(rng) * 3);
        for (const char* format : {"%.17g", "%.6f", "%.3e"}) {
            std::snprintf(buf, sizeof buf, format, d);
            expectSame(buf);
        }
    }
}

} // namespace
} // namespace slerpviz
