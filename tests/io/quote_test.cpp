// Values in messages: short ones whole, long ones by their first 80 characters and their size.
#include "io/quote.hpp"

#include <gtest/gtest.h>

namespace slerpviz {
namespace {

TEST(Quote, ShortValuesAreShownWhole) {
    EXPECT_EQ(quotedValue("warp"), "'warp'");
    EXPECT_EQ(clipped("1,2,3"), "1,2,3");
    EXPECT_EQ(quotedValue(std::string(80, 'a')), "'" + std::string(80, 'a') + "'");
}

TEST(Quote, LongValuesAreClippedWithTheirSize) {
    const std::string big(5 << 20, 'x');
    const std::string q = quotedValue(big);
    EXPECT_EQ(q, "'" + std::string(80, 'x') + "...' (5242880 bytes)");
    EXPECT_LT(clipped(big).size(), 120u);
}

TEST(Quote, ControlCharactersAreEscapedAndUtf8IsNotCut) {
    EXPECT_EQ(clipped("a\nb\x1b[2J"), "a\\x0ab\\x1b[2J");
    // "é" is two bytes; clipping at 3 must not leave half of the second one.
    const std::string s = "ab\xc3\xa9" "cdef";
    const std::string c = clipped(s, 3);
    EXPECT_EQ(c.substr(0, 2), "ab");
    EXPECT_EQ(c.find('\xc3'), std::string::npos) << c;
}

} // namespace
} // namespace slerpviz
