// lookUpFont: DejaVu Sans through fontconfig when it is there, the best sans-serif match only when
// it is TrueType, $SLERPVIZ_FONT used as given or refused, and a message naming the problem when
// no font is usable. Each case gives fontconfig a configuration of its own (FONTCONFIG_FILE) that
// lists one folder of fonts copied from fonts-dejavu-core (a build dependency).
#include "render/font_lookup.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace slerpviz {
namespace {

namespace fs = std::filesystem;

const fs::path kDejaVu = "/usr/share/fonts/truetype/dejavu";

// A one-glyph bitmap font: what fontconfig reports as format "BDF".
constexpr const char* kBdfFont = R"(STARTFONT 2.1
FONT -misc-tiny-medium-r-normal--8-80-75-75-c-80-iso10646-1
SIZE 8 75 75
FONTBOUNDINGBOX 8 8 0 0
STARTPROPERTIES 3
FAMILY_NAME "Tiny"
FONT_ASCENT 8
FONT_DESCENT 0
ENDPROPERTIES
CHARS 1
STARTCHAR A
ENCODING 65
SWIDTH 1000 0
DWIDTH 8 0
BBX 8 8 0 0
BITMAP
FF
81
81
FF
81
81
81
81
ENDCHAR
ENDFONT
)";

class FontLookup : public ::testing::Test {
protected:
    void SetUp() override {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        dir = fs::temp_directory_path() /
              ("slerpviz_font_" + std::to_string(::getpid()) + "_" + info->name());
        fs::remove_all(dir);
        fs::create_directories(dir / "fonts");
        const char* old = std::getenv("FONTCONFIG_FILE");
        savedConfig = old ? old : "";
        hadConfig = old != nullptr;
    }
    void TearDown() override {
        if (hadConfig)
            ::setenv("FONTCONFIG_FILE", savedConfig.c_str(), 1);
        else
            ::unsetenv("FONTCONFIG_FILE");
        fs::remove_all(dir);
    }
    // fontconfig sees only dir/fonts, holding copies of these files of fonts-dejavu-core.
    void onlyFonts(const std::vector<std::string>& dejavuFiles) {
        for (const std::string& f : dejavuFiles)
            fs::copy_file(kDejaVu / f, dir / "fonts" / f);
        std::ofstream(dir / "fonts.conf")
            << "<?xml version=\"1.0\"?>\n<fontconfig><dir>" << (dir / "fonts").string()
            << "</dir><cachedir>" << (dir / "cache").string() << "</cachedir></fontconfig>\n";
        ::setenv("FONTCONFIG_FILE", (dir / "fonts.conf").c_str(), 1);
    }
    fs::path dir;
    std::string savedConfig;
    bool hadConfig = false;
};

TEST_F(FontLookup, TheSystemsDejaVuSansIsFound) {
    const FontChoice f = lookUpFont("");
    EXPECT_EQ(fs::path(f.path).filename(), "DejaVuSans.ttf") << f.problem;
    EXPECT_TRUE(f.problem.empty());
}

TEST_F(FontLookup, DejaVuSansIsPreferredToAnyOtherFont) {
    onlyFonts({"DejaVuSerif.ttf", "DejaVuSansMono.ttf", "DejaVuSans.ttf"});
    EXPECT_EQ(lookUpFont("").path, (dir / "fonts/DejaVuSans.ttf").string());
}

TEST_F(FontLookup, WithoutDejaVuSansTheBestMatchIsTakenIfItIsTrueType) {
    onlyFonts({"DejaVuSerif.ttf"});
    const FontChoice f = lookUpFont("");
    EXPECT_EQ(f.path, (dir / "fonts/DejaVuSerif.ttf").string()) << f.problem;
}

TEST_F(FontLookup, ABitmapFontIsNotTaken) {
    onlyFonts({});
    std::ofstream(dir / "fonts/tiny.bdf") << kBdfFont;
    const FontChoice f = lookUpFont("");
    EXPECT_TRUE(f.path.empty()) << f.path;
    EXPECT_NE(f.problem.find(
                  "no usable font: fontconfig has no DejaVu Sans, and its best sans-serif match, " +
                  (dir / "fonts/tiny.bdf").string() + " is BDF, not TrueType"),
              std::string::npos)
        << f.problem;
    EXPECT_NE(f.problem.find("install fonts-dejavu-core, or set SLERPVIZ_FONT"), std::string::npos)
        << f.problem;
}

TEST_F(FontLookup, NoFontAtAllIsSaidSo) {
    onlyFonts({});
    const FontChoice f = lookUpFont("");
    EXPECT_TRUE(f.path.empty()) << f.path;
    EXPECT_NE(
        f.problem.find("no usable font: fontconfig has no DejaVu Sans (it finds no font at all)"),
        std::string::npos)
        << f.problem;
}

TEST_F(FontLookup, TheOverrideIsUsedAsGivenOrRefused) {
    onlyFonts({}); // the override needs no fontconfig: it is never asked
    const std::string serif = (kDejaVu / "DejaVuSerif.ttf").string();
    EXPECT_EQ(lookUpFont(serif).path, serif);

    const FontChoice missing = lookUpFont((dir / "nope.ttf").string());
    EXPECT_TRUE(missing.path.empty());
    EXPECT_NE(missing.problem.find("no usable font (SLERPVIZ_FONT): " +
                                   (dir / "nope.ttf").string() + ": cannot open"),
              std::string::npos)
        << missing.problem;

    std::ofstream(dir / "text.ttf") << "not a font at all\n";
    EXPECT_NE(lookUpFont((dir / "text.ttf").string())
                  .problem.find("not a TrueType font stb_truetype can read"),
              std::string::npos);

    // A truncated copy: its table directory points past the end of the file.
    std::ifstream in(kDejaVu / "DejaVuSans.ttf", std::ios::binary);
    std::string head(4096, '\0');
    in.read(head.data(), std::streamsize(head.size()));
    std::ofstream(dir / "cut.ttf", std::ios::binary) << head;
    EXPECT_NE(lookUpFont((dir / "cut.ttf").string())
                  .problem.find("not a TrueType font stb_truetype can read"),
              std::string::npos);
    EXPECT_NE(lookUpFont("/dev/zero").problem.find("is a character device"), std::string::npos);
}

} // namespace
} // namespace slerpviz
