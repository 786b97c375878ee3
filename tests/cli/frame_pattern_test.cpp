// The frame-pattern parser (app/frame_pattern.cpp) against the std::regex search it replaced, on
// short random names where that regex is safe; and on 40,000-character names, where libstdc++'s
// recursive std::regex overflowed the stack.
#include "frame_pattern.hpp"

#include <gtest/gtest.h>

#include <random>
#include <regex>

namespace {

using slerpviz::FramePattern;
using slerpviz::parseFramePattern;

// The old parser, kept here as the reference (it is exact on names a few dozen characters long).
std::optional<FramePattern> byRegex(const std::string& name, std::string& error) {
    error.clear();
    static const std::regex re(R"(%%|%(\d*)d|\{(\d*)\})");
    std::optional<FramePattern> found;
    bool printfStyle = false;
    size_t at = 0, end = 0;
    for (auto it = std::sregex_iterator(name.begin(), name.end(), re); it != std::sregex_iterator();
         ++it) {
        const std::smatch& m = *it;
        if (m.str() == "%%") continue;
        if (found) {
            error = "two";
            return std::nullopt;
        }
        printfStyle = m[1].matched;
        const std::string digits = printfStyle ? m[1].str() : m[2].str();
        if (digits.size() > 2 || (!digits.empty() && std::stoi(digits) > 9)) {
            error = "wide";
            return std::nullopt;
        }
        found = FramePattern{{}, {}, digits.empty() ? 0 : std::stoi(digits)};
        at = size_t(m.position());
        end = at + size_t(m.length());
    }
    if (!found) return std::nullopt;
    found->prefix = name.substr(0, at);
    found->suffix = name.substr(end);
    if (printfStyle)
        for (std::string* part : {&found->prefix, &found->suffix})
            for (size_t i = part->find("%%"); i != std::string::npos; i = part->find("%%", i + 1))
                part->erase(i, 1);
    return found;
}

TEST(FramePattern, AgreesWithTheRegexItReplaced) {
    std::mt19937 rng(28);
    const std::string alphabet = "%{}d0129x.";
    int numbered = 0, refused = 0;
    for (int n = 0; n < 20000; ++n) {
        std::string name(size_t(rng() % 12), ' ');
        for (char& c : name)
            c = alphabet[rng() % alphabet.size()];
        std::string e1, e2;
        const auto a = parseFramePattern(name, e1), b = byRegex(name, e2);
        ASSERT_EQ(a.has_value(), b.has_value()) << name;
        ASSERT_EQ(e1.empty(), e2.empty()) << name;
        if (!e1.empty()) ++refused;
        if (!a) continue;
        ++numbered;
        EXPECT_EQ(a->prefix, b->prefix) << name;
        EXPECT_EQ(a->suffix, b->suffix) << name;
        EXPECT_EQ(a->width, b->width) << name;
    }
    EXPECT_GT(numbered, 1000); // the sample reaches every branch
    EXPECT_GT(refused, 200);   // 338 with this seed: two numbers, or too wide
}

TEST(FramePattern, LongNamesAreReadInOnePass) {
    std::string error;
    EXPECT_FALSE(parseFramePattern("f_{" + std::string(40000, '0') + "}.png", error));
    EXPECT_NE(error.find("at most 9 digits"), std::string::npos);
    EXPECT_FALSE(parseFramePattern("f_%" + std::string(40000, '0') + "d.png", error));
    EXPECT_NE(error.find("at most 9 digits"), std::string::npos);
    std::string percents;
    for (int i = 0; i < 20000; ++i)
        percents += "%%";
    EXPECT_FALSE(parseFramePattern(percents + ".png", error));
    EXPECT_TRUE(error.empty());
    const auto p = parseFramePattern(percents + "{04}" + std::string(40000, '{') + ".png", error);
    ASSERT_TRUE(p) << error;
    EXPECT_EQ(p->width, 4);
    EXPECT_EQ(p->prefix.size(), 40000u);
}

} // namespace
