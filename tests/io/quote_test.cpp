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

// C1 controls (CSI is U+009B, C2 9B in UTF-8) are escaped like C0 ones; other UTF-8 is kept.
TEST(Quote, C1ControlsAreEscaped) {
    EXPECT_EQ(clipped("a\xc2\x9b" "2J"), "a\\xc2\\x9b2J");
    EXPECT_EQ(clipped("\xc2\xa9"), "\xc2\xa9"); // the copyright sign, U+00A9: printable
}

// File names: as they are when ordinary, quoted when they hold a control or are long.
TEST(Quote, ShownPathQuotesOnlyWhatCouldHarmTheTerminal) {
    EXPECT_EQ(shownPath("lessons/default.json"), "lessons/default.json");
    EXPECT_EQ(shownPath("caf\xc3\xa9.json"), "caf\xc3\xa9.json");
    EXPECT_EQ(shownPath("a\x1b]0;x\x07.json"), "'a\\x1b]0;x\\x07.json'");
    EXPECT_EQ(shownPath("x\ny"), "'x\\x0ay'");
    EXPECT_EQ(shownPath("\xc2\x9b" "2J"), "'\\xc2\\x9b2J'");
    EXPECT_EQ(shownPath(""), "''");
    const std::string longName(300, 'n');
    EXPECT_EQ(shownPath(longName), quotedValue(longName));
    EXPECT_EQ(shownPath(std::string(160, 'n')), std::string(160, 'n'));
}

} // namespace
} // namespace slerpviz
