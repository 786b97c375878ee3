// Asking fontconfig for DejaVu Sans, and checking that stb_truetype can read what it answers
// (font/truetype_check.hpp).
// Without fontconfig (the web build), the font is the copy packaged with the data.
#include "font_lookup.hpp"

#include "font/truetype_check.hpp"
#include "io/data_dir.hpp"
#include "io/files.hpp"

#ifdef SLERPVIZ_HAVE_FONTCONFIG
#include <fontconfig/fontconfig.h>
#endif

#include <cstdlib>
#include <strings.h>

namespace slerpviz {
namespace {

constexpr const char* kPreferred = "DejaVu Sans";
#ifdef SLERPVIZ_HAVE_FONTCONFIG
constexpr const char* kWhatToDo =
    "install fonts-dejavu-core, or set SLERPVIZ_FONT to a TrueType (.ttf) file";
#endif

// Empty when stb_truetype can read the file's first font for every code point baked, else why
// not: it trusts every offset and count in the file (font/truetype_check.hpp).
std::string unreadableBecause(const std::string& path) {
    const InputFile in = readInputFile(path);
    if (!in.ok) return in.error;
    if (std::string why = trueTypeProblem(in.bytes); !why.empty())
        return path + ": not a TrueType font stb_truetype can read (" + why + ")";
    return {};
}

#ifdef SLERPVIZ_HAVE_FONTCONFIG
// What fontconfig's best match for `name` is: its file and whether it is `name`'s family.
struct Match {
    std::string file, format;
    int index = 0;
    bool sameFamily = false;
};

Match bestMatch(FcConfig* config, const char* name) {
    Match m;
    FcPattern* pattern = FcNameParse(reinterpret_cast<const FcChar8*>(name));
    if (!pattern) return m;
    FcConfigSubstitute(config, pattern, FcMatchPattern);
    FcDefaultSubstitute(pattern);
    FcResult result = FcResultNoMatch;
    FcPattern* font = FcFontMatch(config, pattern, &result);
    FcPatternDestroy(pattern);
    if (!font) return m;
    FcChar8* s = nullptr;
    if (FcPatternGetString(font, FC_FILE, 0, &s) == FcResultMatch)
        m.file = reinterpret_cast<char*>(s);
    if (FcPatternGetString(font, FC_FONTFORMAT, 0, &s) == FcResultMatch)
        m.format = reinterpret_cast<char*>(s);
    FcPatternGetInteger(font, FC_INDEX, 0, &m.index);
    for (int i = 0; FcPatternGetString(font, FC_FAMILY, i, &s) == FcResultMatch; ++i)
        m.sameFamily = m.sameFamily || ::strcasecmp(reinterpret_cast<char*>(s), name) == 0;
    FcPatternDestroy(font);
    return m;
}

// Empty when m is a font the program can draw with, else why not.
std::string unusableBecause(const Match& m) {
    if (m.file.empty()) return "it finds no font at all";
    if (m.format != "TrueType")
        return m.file + " is " + (m.format.empty() ? "of no known format" : m.format) +
               ", not TrueType";
    if (m.index != 0)
        return m.file + " is face " + std::to_string(m.index) +
               " of a collection (only the first is read)";
    return unreadableBecause(m.file);
}

#endif

} // namespace

FontChoice lookUpFont(const std::string& overridePath) {
    if (!overridePath.empty()) {
        if (std::string why = unreadableBecause(overridePath); !why.empty())
            return {"", "no usable font (SLERPVIZ_FONT): " + why + "; unset it to use " +
                            kPreferred + " through fontconfig"};
        return {overridePath, ""};
    }
#ifndef SLERPVIZ_HAVE_FONTCONFIG
    const std::string packaged = assetDir() + "/fonts/DejaVuSans.ttf";
    if (std::string why = unreadableBecause(packaged); !why.empty())
        return {"", "no usable font: the packaged " + std::string(kPreferred) + ": " + why};
    return {packaged, ""};
#else
    // A configuration of our own, loaded now and freed after: the answer depends on
    // FONTCONFIG_FILE as it is at this call, and nothing of fontconfig's stays behind.
    FcConfig* config = FcInitLoadConfigAndFonts();
    if (!config)
        return {"", std::string("no usable font: fontconfig cannot load its configuration; ") +
                        kWhatToDo};
    const Match preferred = bestMatch(config, kPreferred);
    const Match sans = bestMatch(config, "sans-serif");
    FcConfigDestroy(config);
    const std::string preferredWhyNot = preferred.sameFamily ? unusableBecause(preferred) : "";
    if (preferred.sameFamily && preferredWhyNot.empty()) return {preferred.file, ""};
    const std::string sansWhyNot = unusableBecause(sans);
    if (sansWhyNot.empty()) return {sans.file, ""};
    std::string why =
        preferred.sameFamily ? preferredWhyNot : "fontconfig has no " + std::string(kPreferred);
    if (sans.file.empty())
        why += " (" + sansWhyNot + ")";
    else if (sans.file != preferred.file || !preferred.sameFamily)
        why += ", and its best sans-serif match, " + sansWhyNot;
    return {"", "no usable font: " + why + "; " + kWhatToDo};
#endif
}

const FontChoice& defaultFont() {
    static const FontChoice font = [] {
        const char* env = std::getenv("SLERPVIZ_FONT");
        return lookUpFont(env ? env : "");
    }();
    return font;
}

} // namespace slerpviz
