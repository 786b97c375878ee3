// The font check (font/truetype_check.hpp) against damaged copies of DejaVu Sans: 24 seeded
// corruptions of its tables (loca offsets, glyph outlines, cmap, the metrics, the directory, a
// cut) are each refused, or, when the check lets one pass, baked without a crash the two ways the
// program bakes (the renderer's bakeFont and ImGui's atlas, both through libstb). Before the
// check, a loca offset past glyf and random bytes in glyf crashed both (139).
#include "font/truetype_check.hpp"
#include "render/text.hpp"

#include <imgui.h>

#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

namespace slerpviz {
namespace {

namespace fs = std::filesystem;

const char* const kDejaVu = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";

std::string slurp(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

std::uint32_t be(const std::string& b, size_t at, int n) {
    std::uint32_t v = 0;
    for (int i = 0; i < n; ++i)
        v = v << 8 | std::uint8_t(b[at + size_t(i)]);
    return v;
}
void put(std::string& b, size_t at, int n, std::uint32_t v) {
    for (int i = n - 1; i >= 0; --i, v >>= 8)
        b[at + size_t(i)] = char(v & 0xff);
}

// A table's place in the file: {offset, length, directory entry}.
struct Table {
    size_t at, length, entry;
};
Table table(const std::string& font, const char* tag) {
    for (size_t i = 0, n = be(font, 4, 2); i < n; ++i)
        if (font.compare(12 + 16 * i, 4, tag) == 0)
            return {be(font, 12 + 16 * i + 8, 4), be(font, 12 + 16 * i + 12, 4), 12 + 16 * i};
    ADD_FAILURE() << "DejaVu Sans has no " << tag;
    return {0, 0, 0};
}

// The k-th corruption (k / 2 its kind), drawn from rng.
std::string corrupted(const std::string& font, int k, std::mt19937& rng) {
    std::string b = font;
    auto pick = [&](size_t n) { return size_t(rng() % n); };
    const Table loca = table(b, "loca"), glyf = table(b, "glyf"), cmap = table(b, "cmap");
    const Table hhea = table(b, "hhea"), maxp = table(b, "maxp"), head = table(b, "head");
    const bool longLoca = be(b, head.at + 50, 2) == 1;
    const size_t glyphs = be(b, maxp.at + 4, 2), entry = longLoca ? 4 : 2;
    // The glyphs of the Latin letters and digits lie among the first ~100.
    const size_t g = 1 + pick(100);
    switch (k / 2) {
    case 0: // a loca offset past glyf
        put(b, loca.at + entry * g, int(entry), 0x7fff0000u >> (longLoca ? 0 : 16));
        break;
    case 1: // two loca offsets out of order
        put(b, loca.at + entry * g, int(entry), be(b, loca.at + entry * (g + 2), int(entry)));
        break;
    case 2: // random bytes in the letters' outlines
        for (int i = 0; i < 400; ++i)
            b[glyf.at + pick(glyf.length / 20)] = char(rng());
        break;
    case 3: { // a glyph's contour count or first end point made huge
        const size_t at =
            glyf.at + (longLoca ? be(b, loca.at + 4 * g, 4) : 2 * be(b, loca.at + 2 * g, 2));
        put(b, at + (k % 2 ? 10 : 0), 2, 0x7000 + std::uint32_t(pick(0x8fff)));
        break;
    }
    case 4: // the picked cmap subtable's header (format 4: segCountX2, searchRange, ...)
        for (size_t r = 0; r < be(b, cmap.at + 2, 2); ++r) {
            const size_t sub = cmap.at + be(b, cmap.at + 4 + 8 * r + 4, 4);
            put(b, sub + 6 + 2 * pick(4), 2, std::uint32_t(rng()));
        }
        break;
    case 5: // a cmap record's offset
        put(b, cmap.at + 4 + 8 * pick(be(b, cmap.at + 2, 2)) + 4, 4, std::uint32_t(rng()));
        break;
    case 6: // the long metrics' count: none, or more than the glyphs
        put(b, hhea.at + 34, 2, k % 2 ? 0 : std::uint32_t(glyphs + 1 + pick(1000)));
        break;
    case 7: // more glyphs than loca and hmtx hold
        put(b, maxp.at + 4, 2, 0xffff);
        break;
    case 8: // the loca format flipped, or unknown
        put(b, head.at + 50, 2, k % 2 ? 2 : (longLoca ? 0 : 1));
        break;
    case 9: // a table's offset or length in the directory
        put(b, 12 + 16 * pick(be(b, 4, 2)) + (k % 2 ? 8 : 12), 4, std::uint32_t(rng()));
        break;
    case 10: // the file cut short
        b.resize(pick(b.size()));
        break;
    default: // a few bytes anywhere
        for (int i = 0; i < 8; ++i)
            b[pick(b.size())] = char(rng());
        break;
    }
    return b;
}

// The program's two bakes of the font: the renderer's atlas and ImGui's (its own packing, 2x
// oversampling), for the code points the check read for; Debian's libimgui calls libstb.
void bakeWithImGui(const std::string& bytes) {
    ImGuiContext* ctx = ImGui::CreateContext();
    const std::vector<unsigned> list = bakedCodePointList();
    const std::vector<ImWchar> ranges(list.begin(), list.end());
    ImFontConfig cfg;
    cfg.FontDataOwnedByAtlas = false;
    cfg.OversampleH = 2;
    ImGui::GetIO().Fonts->AddFontFromMemoryTTF(const_cast<char*>(bytes.data()), int(bytes.size()),
                                               16.0f, &cfg, ranges.data());
    ImGui::GetIO().Fonts->Build();
    ImGui::DestroyContext(ctx);
}
void bakeBoth(const std::string& path, const std::string& bytes) {
    (void)bakeFont(path, 16.0f);
    bakeWithImGui(bytes);
}

TEST(FontCheck, DejaVuSansPassesAndIsBaked) {
    const std::string font = slurp(kDejaVu);
    ASSERT_FALSE(font.empty()) << kDejaVu << " missing (fonts-dejavu-core)";
    EXPECT_EQ(trueTypeProblem(font), "");
    bakeBoth(kDejaVu, font);
}

TEST(FontCheck, DamagedCopiesAreRefusedOrBakeWithoutACrash) {
    const std::string font = slurp(kDejaVu);
    ASSERT_FALSE(font.empty()) << kDejaVu << " missing (fonts-dejavu-core)";
    const fs::path dir =
        fs::temp_directory_path() / ("slerpviz_font_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    std::mt19937 rng(28);
    int refused = 0;
    for (int k = 0; k < 24; ++k) {
        const std::string bad = corrupted(font, k, rng);
        const std::string problem = trueTypeProblem(bad);
        if (!problem.empty()) {
            ++refused;
            continue;
        }
        // Let through: it must then be harmless to both bakes.
        const fs::path path = dir / ("passed_" + std::to_string(k) + ".ttf");
        std::ofstream(path, std::ios::binary) << bad;
        SCOPED_TRACE("corruption " + std::to_string(k) + " passed the check");
        bakeBoth(path.string(), bad);
    }
    fs::remove_all(dir);
    EXPECT_GE(refused, 20) << "most of these damage what stb_truetype reads";
}

// DejaVu's format-4 cmap made the one stb_truetype picks (the last record pointed at it), with
// every segment ending by U+1FFF: the search for U+2000 ends at a segment below it. libstb's v1.26
// returns 0 there; ImGui's imstb_truetype.h (v1.20, what an ImGui built from source compiles)
// asserts (a test program with it aborted, 134). Refused (fuzz_font compiles that copy too).
TEST(FontCheck, AFormat4CmapEndingBelowTheBakedCodePointsIsRefused) {
    std::string b = slurp(kDejaVu);
    ASSERT_FALSE(b.empty());
    const Table cmap = table(b, "cmap");
    const size_t records = be(b, cmap.at + 2, 2);
    std::uint32_t format4 = 0;
    for (size_t r = 0; r < records; ++r)
        if (const std::uint32_t at = be(b, cmap.at + 4 + 8 * r + 4, 4); be(b, cmap.at + at, 2) == 4)
            format4 = at;
    ASSERT_NE(format4, 0u);
    put(b, cmap.at + 4 + 8 * (records - 1) + 4, 4, format4);
    EXPECT_EQ(trueTypeProblem(b), "") << "format 4 as DejaVu has it is read";
    const size_t sub = cmap.at + format4, segs = be(b, sub + 6, 2) / 2;
    for (size_t i = 0; i < segs; ++i)
        put(b, sub + 14 + 2 * i, 2, std::min<std::uint32_t>(be(b, sub + 14 + 2 * i, 2), 0x1fff));
    EXPECT_EQ(trueTypeProblem(b), "cmap: the search for U+2000 ends at a segment below it "
                                  "(stb_truetype asserts)");
}

// Every byte of the directory and of the tables the check reads, cut at every length up to the
// glyphs: a cut is refused by its name, never read past its end (an ASan build would say).
TEST(FontCheck, EveryCutOfTheHeaderIsRefused) {
    const std::string font = slurp(kDejaVu);
    ASSERT_FALSE(font.empty());
    for (size_t n = 0; n < 12 + 16 * be(font, 4, 2) + 64; ++n)
        EXPECT_NE(trueTypeProblem(font.substr(0, n)), "") << n;
}

} // namespace
} // namespace slerpviz
