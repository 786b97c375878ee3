// The panels' text breaks its lines at blanks only: a number is never split at its decimal point,
// as ImGui 1.86's own wrapping does ("+0." at the end of a line, "140" on the next). Label "ui".
#include "ui/ui_common.hpp"

#include <imgui.h>

#include <gtest/gtest.h>

#include <random>
#include <string>
#include <string_view>
#include <vector>

namespace slerpviz::uidetail {
namespace {

float oneAChar(std::string_view s) {
    return float(s.size());
}

std::vector<std::string> linesOf(const std::string& s) {
    std::vector<std::string> lines;
    size_t start = 0;
    for (size_t nl = s.find('\n'); nl != std::string::npos; nl = s.find('\n', start)) {
        lines.push_back(s.substr(start, nl - start));
        start = nl + 1;
    }
    lines.push_back(s.substr(start));
    return lines;
}

TEST(BreakAtBlanks, NumbersStayWhole) {
    const std::string quat = "q(h) = +0.868 +0.140 +0.093 +0.467";
    EXPECT_EQ(breakAtBlanks(quat, 14, oneAChar), "q(h) = +0.868\n+0.140 +0.093\n+0.467");
    EXPECT_EQ(breakAtBlanks(quat, 100, oneAChar), quat); // fits: unchanged
    // A word wider than the line is split: a path after a '/' (or '.', ',', ';', '-', '_'),
    // else after the last character that fits, never inside a UTF-8 character.
    EXPECT_EQ(breakAtBlanks("saved: /home/teacher/pictures/shot.png", 16, oneAChar),
              "saved:\n/home/teacher/\npictures/shot.\npng");
    EXPECT_EQ(breakAtBlanks("abcdefghij", 4, oneAChar), "abcd\nefgh\nij");
    EXPECT_EQ(breakAtBlanks("x \xCE\xA9\xCE\xA9\xCE\xA9", 3, oneAChar),
              "x\n\xCE\xA9\n\xCE\xA9\n\xCE\xA9");
    EXPECT_EQ(breakAtBlanks("abc", 0, oneAChar), "a\nb\nc"); // at least a character a line
    EXPECT_EQ(breakAtBlanks("a b", 0, oneAChar), "a\nb");
    // Line breaks already there are kept, and each line is broken on its own.
    EXPECT_EQ(breakAtBlanks("ab cd\nef gh ij", 5, oneAChar), "ab cd\nef gh\nij");
    // An indent is no place to break; extra blanks at a break are dropped.
    EXPECT_EQ(breakAtBlanks("  ab cd", 5, oneAChar), "  ab\ncd");
    EXPECT_EQ(breakAtBlanks("abc   def", 4, oneAChar), "abc\ndef");
    EXPECT_EQ(breakAtBlanks("", 4, oneAChar), "");
}

// Random texts of words and numbers, a random width: the breaks replace blanks only, every line
// fits unless it is one word, and no line could have taken the next line's first word (greedy).
TEST(BreakAtBlanks, GreedyAtBlanksOverRandomTexts) {
    std::mt19937 rng(20261217);
    const std::string chars = "abcxyz0123456789.,;()=+-";
    for (int trial = 0; trial < 3000; ++trial) {
        std::vector<std::string> words(std::uniform_int_distribution<int>(1, 12)(rng));
        for (std::string& w : words) {
            w.resize(std::uniform_int_distribution<size_t>(1, 9)(rng));
            for (char& c : w)
                c = chars[std::uniform_int_distribution<size_t>(0, chars.size() - 1)(rng)];
        }
        std::string text;
        for (const std::string& w : words)
            text += (text.empty() ? "" : " ") + w;
        // At least the longest word: no word is split (that case is the test above).
        const float width = float(std::uniform_int_distribution<int>(9, 40)(rng));
        const std::string out = breakAtBlanks(text, width, oneAChar);
        SCOPED_TRACE("text \"" + text + "\", width " + std::to_string(int(width)) + ": \"" + out +
                     "\"");
        ASSERT_EQ(out.size(), text.size());
        for (size_t i = 0; i < out.size(); ++i)
            if (out[i] != text[i]) {
                ASSERT_TRUE(out[i] == '\n' && text[i] == ' ') << "at " << i;
            }
        const std::vector<std::string> lines = linesOf(out);
        for (size_t i = 0; i < lines.size(); ++i) {
            const bool oneWord = lines[i].find(' ') == std::string::npos;
            EXPECT_TRUE(float(lines[i].size()) <= width || oneWord) << "line " << i;
            if (i + 1 < lines.size()) {
                const std::string next = lines[i + 1].substr(0, lines[i + 1].find(' '));
                EXPECT_GT(float(lines[i].size() + 1 + next.size()), width) << "line " << i;
            }
        }
    }
}

// In a panel: ImGui's own TextWrapped splits "+0.140" after its point; panelTextWrapped draws the
// same four numbers one to a line, as one item (one rectangle: the tooltips' hover test).
TEST(PanelText, WrapsAtBlanksWhereImGuiSplitsNumbers) {
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;
    io.DisplaySize = ImVec2(800, 600);
    unsigned char* pixels = nullptr;
    int w = 0, h = 0;
    io.Fonts->GetTexDataAsRGBA32(&pixels, &w, &h); // the default font, monospaced
    ImGui::NewFrame();
    const float charW = ImGui::CalcTextSize("0").x;
    const std::string numbers = "+0.868 +0.140 +0.093 +0.467";
    ASSERT_FLOAT_EQ(ImGui::CalcTextSize(numbers.c_str()).x, charW * float(numbers.size()));
    // Lines 10.5 characters wide: two numbers with their blank (13) do not fit on one.
    ImGui::SetNextWindowPos(ImVec2(0, 0));
    ImGui::SetNextWindowSize(ImVec2(400, 300));
    ImGui::Begin("narrow");
    const float lineH = ImGui::GetTextLineHeight();
    ImGui::PushTextWrapPos(ImGui::GetCursorPosX() + 10.5f * charW);
    ImGui::TextWrapped("%s", numbers.c_str());
    const float imguiH = ImGui::GetItemRectSize().y;
    ImGui::PopTextWrapPos();
    ImGui::PushTextWrapPos(ImGui::GetCursorPosX() + 10.5f * charW);
    panelText("%s", numbers.c_str());
    const float oursH = ImGui::GetItemRectSize().y;
    ImGui::PopTextWrapPos();
    ImGui::End();
    ImGui::EndFrame();
    ImGui::DestroyContext();
    // ImGui: "+0.868 +0." / "140 +0.093" / "+0.467"; ours: one number a line.
    EXPECT_FLOAT_EQ(imguiH, 3 * lineH);
    EXPECT_FLOAT_EQ(oursH, 4 * lineH);
}

} // namespace
} // namespace slerpviz::uidetail
