// stb_truetype atlas baking and text layout.
#include "text.hpp"

#include "io/files.hpp"

#include <stb_truetype.h>

#include <cstring>
#include <iterator>
#include <stdexcept>

namespace slerpviz {
namespace {

// Baked code point ranges: ASCII, Latin-1 (degree sign, middle dot), Greek (omega, Omega, theta),
// general punctuation (dashes), super/subscripts, arrows and mathematical operators (minus, the
// square root, not equal, approx): what lesson captions write.
// All inside bakedCodePoints() (font/truetype_check.hpp), which the font is checked for.
struct Range {
    int first, count;
};
constexpr Range kRanges[] = {{32, 95}, {0xA0, 96}, {0x391, 57}, {0x2010, 0x20}, {0x2070, 0x30}, {0x2190, 0x10}, {0x2200, 0x70}};
constexpr int kRangeCount = int(std::size(kRanges));

int glyphCount() {
    int n = 0;
    for (const Range& r : kRanges) n += r.count;
    return n;
}

// Index of code point cp in the packed array, or -1.
int glyphIndex(unsigned cp) {
    int base = 0;
    for (const Range& r : kRanges) {
        if (cp >= unsigned(r.first) && cp < unsigned(r.first + r.count)) return base + int(cp) - r.first;
        base += r.count;
    }
    return -1;
}

unsigned nextCodePoint(const std::string& s, size_t& i) {
    const unsigned char c = static_cast<unsigned char>(s[i++]);
    if (c < 0x80) return c;
    int extra = (c >= 0xF0) ? 3 : (c >= 0xE0) ? 2 : (c >= 0xC0) ? 1 : 0;
    unsigned cp = c & (0x3Fu >> extra);
    while (extra-- > 0 && i < s.size()) cp = (cp << 6) | (static_cast<unsigned char>(s[i++]) & 0x3Fu);
    return cp;
}

// Packs every range's glyphs at pixelSize into a's pixels; false when they do not all fit.
bool packGlyphs(const std::vector<unsigned char>& ttf, float pixelSize, FontAtlas& a,
                stbtt_packedchar* chars) {
    stbtt_pack_context pc;
    if (!stbtt_PackBegin(&pc, a.pixels.data(), a.width, a.height, 0, 1, nullptr))
        throw std::runtime_error("font atlas: out of memory");
    stbtt_pack_range ranges[kRangeCount];
    int base = 0;
    for (int i = 0; i < kRangeCount; ++i) {
        std::memset(&ranges[i], 0, sizeof ranges[i]);
        ranges[i].font_size = pixelSize;
        ranges[i].first_unicode_codepoint_in_range = kRanges[i].first;
        ranges[i].num_chars = kRanges[i].count;
        ranges[i].chardata_for_range = chars + base;
        base += kRanges[i].count;
    }
    stbtt_PackSetOversampling(&pc, 1, 1);
    const int ok = stbtt_PackFontRanges(&pc, ttf.data(), 0, ranges, kRangeCount);
    stbtt_PackEnd(&pc);
    return ok != 0;
}

} // namespace

FontAtlas bakeFont(const std::string& ttfPath, float pixelSize) {
    // Through the one bounded reader (the file was checked when it was looked up, and may have
    // been replaced by a FIFO or a device since).
    const InputFile in = readInputFile(ttfPath);
    if (!in.ok)
        throw std::runtime_error("cannot read font: " + in.error +
                                 " (install fonts-dejavu-core or set SLERPVIZ_FONT)");
    const std::vector<unsigned char> ttf(in.bytes.begin(), in.bytes.end());
    stbtt_fontinfo info;
    if (ttf.empty() || !stbtt_InitFont(&info, ttf.data(), stbtt_GetFontOffsetForIndex(ttf.data(), 0))) {
        throw std::runtime_error("font " + ttfPath + " is not a TrueType font");
    }
    FontAtlas a;
    a.pixelSize = pixelSize;
    // ~500 glyphs of up to ~pixelSize^2 each: a square side of 24 pixelSize has room to spare,
    // except below ~3 px, where each glyph's padding and rounding outweigh it (a graph label fitted
    // into a 52x150 picture: 'glyphs do not fit the atlas', exit 70); then the side is doubled.
    a.width = 64;
    while (a.width < int(24.0f * pixelSize) && a.width < 4096)
        a.width *= 2;
    a.packed.resize(sizeof(stbtt_packedchar) * size_t(glyphCount()));
    auto* chars = reinterpret_cast<stbtt_packedchar*>(a.packed.data());
    for (;; a.width *= 2) {
        a.height = a.width;
        a.pixels.assign(size_t(a.width) * size_t(a.height), 0);
        if (packGlyphs(ttf, pixelSize, a, chars)) break;
        if (a.width >= 4096)
            throw std::runtime_error("font " + ttfPath + ": glyphs do not fit the atlas");
    }
    int ascent = 0, descent = 0, gap = 0;
    stbtt_GetFontVMetrics(&info, &ascent, &descent, &gap);
    a.ascent = float(ascent) * stbtt_ScaleForPixelHeight(&info, pixelSize);
    return a;
}

float layoutText(const FontAtlas& atlas, const std::string& utf8, float x, float baseline,
                 std::vector<GlyphQuad>* out) {
    const auto* chars = reinterpret_cast<const stbtt_packedchar*>(atlas.packed.data());
    float penX = x, penY = baseline;
    for (size_t i = 0; i < utf8.size();) {
        int g = glyphIndex(nextCodePoint(utf8, i));
        if (g < 0) g = glyphIndex('?');
        stbtt_aligned_quad q;
        stbtt_GetPackedQuad(chars, atlas.width, atlas.height, g, &penX, &penY, &q, 1);
        if (out) out->push_back({q.x0, q.y0, q.x1, q.y1, q.s0, q.t0, q.s1, q.t1});
    }
    return penX - x;
}

} // namespace slerpviz
