// trueTypeProblem(): stb_truetype's reads of a font, made with bounds (see truetype_check.hpp).
// Each check names the stb_truetype function whose read it guards: libstb's v1.26, and the v1.20
// ImGui ships as imstb_truetype.h, which read these tables the same way but for one assertion.
#include "truetype_check.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>

namespace slerpviz {

const std::vector<CodePointRange>& bakedCodePoints() {
    // Latin-1, Greek, general punctuation, super/subscripts, arrows, mathematical operators: the
    // panels' ranges (style.cpp bakes these); the renderer's (text.cpp) lie inside them.
    static const std::vector<CodePointRange> ranges = {{0x0020, 0x00FF}, {0x0370, 0x03FF},
                                                       {0x2000, 0x206F}, {0x2070, 0x209F},
                                                       {0x2190, 0x21FF}, {0x2200, 0x22FF}};
    return ranges;
}

std::vector<unsigned> bakedCodePointList() {
    std::vector<unsigned> list;
    for (const CodePointRange& r : bakedCodePoints()) {
        list.push_back(r.first);
        list.push_back(r.last);
    }
    list.push_back(0);
    return list;
}

namespace {

// Bytes [begin, end) of the file, read big-endian; a read past end fails the whole check.
struct Span {
    std::string_view file;
    size_t begin = 0, end = 0;
    bool holds(size_t at, size_t n) const { return at >= begin && at <= end && n <= end - at; }
    std::uint32_t u8(size_t at) const { return std::uint8_t(file[at]); }
    std::uint32_t u16(size_t at) const { return u8(at) << 8 | u8(at + 1); }
    std::uint32_t u32(size_t at) const { return u16(at) << 16 | u16(at + 2); }
    int s16(size_t at) const { return std::int16_t(std::uint16_t(u16(at))); }
};

struct Font {
    Span all;
    Span head, hhea, maxp, hmtx, loca, glyf, cmap;
    unsigned numGlyphs = 0, longMetrics = 0, unitsPerEm = 0;
    bool longLoca = false;
};

std::string hex(unsigned v) {
    static const char* d = "0123456789ABCDEF";
    std::string s;
    for (int shift = 12; shift >= 0; shift -= 4)
        s += d[(v >> shift) & 15];
    return s;
}

// The table directory (stbtt__find_table: the first entry with the tag).
std::string findTables(Font& f) {
    const Span& a = f.all;
    if (!a.holds(0, 12)) return "shorter than a font header";
    const std::uint32_t tag = a.u32(0);
    if (tag == 0x4F54544F) return "CFF outlines (an OpenType .otf), not TrueType glyf outlines";
    if (tag == 0x74746366) return "a font collection (.ttc), not a single font";
    if (tag != 0x00010000 && tag != 0x74727565) return "not a TrueType font";
    const size_t count = a.u16(4);
    if (!a.holds(12, 16 * count)) return "the table directory runs past the end of the file";
    struct Want {
        const char* tag;
        Span* span;
        size_t minLength;
    } wants[] = {{"head", &f.head, 54}, {"hhea", &f.hhea, 36}, {"maxp", &f.maxp, 6},
                 {"hmtx", &f.hmtx, 0},  {"loca", &f.loca, 0},  {"glyf", &f.glyf, 0},
                 {"cmap", &f.cmap, 4}};
    for (Want& w : wants) {
        bool found = false;
        for (size_t i = 0; i < count && !found; ++i) {
            const size_t entry = 12 + 16 * i;
            if (a.file.compare(entry, 4, w.tag) != 0) continue;
            found = true;
            const size_t at = a.u32(entry + 8), length = a.u32(entry + 12);
            if (!a.holds(at, length)) return std::string(w.tag) + ": runs past the end of the file";
            if (length < w.minLength) return std::string(w.tag) + ": too short";
            *w.span = Span{a.file, at, at + length};
        }
        if (!found) return std::string("no ") + w.tag + " table";
    }
    return {};
}

// stbtt_InitFont, stbtt_GetFontVMetrics, stbtt_ScaleForPixelHeight, stbtt_GetGlyphHMetrics.
std::string checkMetrics(Font& f) {
    f.numGlyphs = f.maxp.u16(f.maxp.begin + 4);
    f.unitsPerEm = f.head.u16(f.head.begin + 18);
    const unsigned locaFormat = f.head.u16(f.head.begin + 50);
    f.longLoca = locaFormat == 1;
    f.longMetrics = f.hhea.u16(f.hhea.begin + 34);
    if (f.numGlyphs == 0) return "maxp: no glyphs";
    if (f.unitsPerEm < 16 || f.unitsPerEm > 16384) return "head: unitsPerEm out of range";
    if (locaFormat > 1) return "head: unknown loca format";
    // The pixel scale is the size over ascent - descent.
    if (f.hhea.s16(f.hhea.begin + 4) - f.hhea.s16(f.hhea.begin + 6) <= 0)
        return "hhea: ascent not above descent";
    // A glyph past the long metrics reads the last of them and its own side bearing.
    if (f.longMetrics == 0 || f.longMetrics > f.numGlyphs) return "hhea: bad number of metrics";
    if (!f.hmtx.holds(f.hmtx.begin, 4 * f.longMetrics + 2 * (f.numGlyphs - f.longMetrics)))
        return "hmtx: shorter than its glyphs' metrics";
    if (!f.loca.holds(f.loca.begin, (f.longLoca ? 4 : 2) * (size_t(f.numGlyphs) + 1)))
        return "loca: shorter than its glyphs";
    return {};
}

// The cmap subtable stbtt_InitFont picks: the last record of platform 0 (Unicode), or of
// platform 3 (Microsoft) with encoding 1 or 10 (Unicode BMP, full). 0 when none.
size_t pickedSubtable(const Span& c, std::string& problem) {
    const size_t records = c.u16(c.begin + 2);
    if (!c.holds(c.begin + 4, 8 * records)) {
        problem = "cmap: its records run past the table";
        return 0;
    }
    size_t picked = 0;
    for (size_t i = 0; i < records; ++i) {
        const size_t r = c.begin + 4 + 8 * i;
        const unsigned platform = c.u16(r), encoding = c.u16(r + 2);
        if (platform == 0 || (platform == 3 && (encoding == 1 || encoding == 10)))
            picked = c.begin + c.u32(r + 4);
    }
    if (picked == 0)
        problem = "cmap: no Unicode subtable";
    else if (!c.holds(picked, 4))
        problem = "cmap: its Unicode subtable lies outside the table";
    return picked;
}

// stbtt_FindGlyphIndex for one code point, each read checked: the glyph, or -1 when a read
// would leave the cmap table, -2 for a format it does not read, -3 where v1.20 asserts.
long glyphOf(const Span& c, size_t map, unsigned cp) {
    const unsigned format = c.u16(map);
    if (format == 0) {
        const unsigned bytes = c.u16(map + 2);
        if (bytes <= 6 || cp >= bytes - 6) return 0;
        return c.holds(map + 6 + cp, 1) ? long(c.u8(map + 6 + cp)) : -1;
    }
    if (format == 6) {
        if (!c.holds(map, 10)) return -1;
        const unsigned first = c.u16(map + 6), count = c.u16(map + 8);
        if (cp < first || cp >= first + count) return 0;
        const size_t at = map + 10 + 2 * size_t(cp - first);
        return c.holds(at, 2) ? long(c.u16(at)) : -1;
    }
    if (format == 4) {
        if (!c.holds(map, 14) || cp > 0xffff) return cp > 0xffff ? 0 : -1;
        const size_t segs = c.u16(map + 6) >> 1;
        size_t searchRange = c.u16(map + 8) >> 1;
        unsigned entrySelector = c.u16(map + 10);
        const size_t rangeShift = c.u16(map + 12) >> 1;
        const size_t endCount = map + 14;
        // The four arrays (and the pad): every read below lies in them or fails.
        if (segs == 0 || !c.holds(endCount, 8 * segs + 2)) return -1;
        auto endAt = [&](size_t entry) { return c.u16(endCount + 2 * entry); };
        // stb's binary search, in entries (its pointer arithmetic / 2), from entry -1.
        long s = 0;
        if (rangeShift >= segs) return -1;
        if (cp >= endAt(rangeShift)) s = long(rangeShift);
        s -= 1;
        while (entrySelector) {
            searchRange >>= 1;
            const long probe = s + long(searchRange);
            if (probe < 0 || size_t(probe) >= segs) return -1;
            if (cp > endAt(size_t(probe))) s = probe;
            --entrySelector;
        }
        s += 1;
        if (s < 0 || size_t(s) >= segs) return -1;
        const size_t item = size_t(s);
        // v1.20 (ImGui's imstb_truetype.h) asserts that the segment found ends at or past cp (a
        // table without its final 0xFFFF segment, or with a bad search header, does not); v1.26
        // returns 0.
        if (cp > endAt(item)) return -3;
        const unsigned start = c.u16(map + 14 + 2 * segs + 2 + 2 * item);
        if (cp < start) return 0;
        const size_t rangeOffsetAt = map + 14 + 6 * segs + 2 + 2 * item;
        const unsigned offset = c.u16(rangeOffsetAt);
        if (offset == 0)
            return long((cp + unsigned(c.s16(map + 14 + 4 * segs + 2 + 2 * item))) & 0xffff);
        const size_t at = rangeOffsetAt + offset + 2 * size_t(cp - start);
        return c.holds(at, 2) ? long(c.u16(at)) : -1;
    }
    if (format == 12 || format == 13) {
        if (!c.holds(map, 16)) return -1;
        const size_t groups = c.u32(map + 12);
        if (groups > (c.end - map) / 12 || !c.holds(map + 16, 12 * groups)) return -1;
        // stb's binary search over the groups, by start and end code point.
        long low = 0, high = long(groups);
        while (low < high) {
            const long mid = low + ((high - low) >> 1);
            const size_t g = map + 16 + 12 * size_t(mid);
            const std::uint32_t first = c.u32(g), last = c.u32(g + 4);
            if (cp < first)
                high = mid;
            else if (cp > last)
                low = mid + 1;
            else {
                const std::uint32_t glyph = c.u32(g + 8);
                return long(format == 12 ? glyph + cp - first : glyph);
            }
        }
        return 0;
    }
    return -2; // a format stb_truetype stops on (an assertion), or does not read
}

// A glyph's bytes in glyf (stbtt__GetGlyfOffset); an empty span for an empty glyph.
std::string glyphBytes(const Font& f, unsigned g, Span& out) {
    const size_t at = f.loca.begin + (f.longLoca ? 4 : 2) * size_t(g);
    const size_t a = f.longLoca ? f.loca.u32(at) : 2 * size_t(f.loca.u16(at));
    const size_t b = f.longLoca ? f.loca.u32(at + 4) : 2 * size_t(f.loca.u16(at + 2));
    if (a > b) return "loca: glyph " + std::to_string(g) + "'s offsets out of order";
    if (b > f.glyf.end - f.glyf.begin)
        return "loca: glyph " + std::to_string(g) + " lies past the end of glyf";
    out = Span{f.all.file, f.glyf.begin + a, f.glyf.begin + b};
    return {};
}

// A simple glyph's outline (stbtt__GetGlyphShapeTT): end points, instructions, flags and
// coordinates inside its bytes; bound is the largest |x| or |y| of its points as stb stores them
// (16 bits).
std::string checkOutline(const Span& g, int contours, const std::string& name, double& bound) {
    const size_t endPts = g.begin + 10;
    if (!g.holds(endPts, 2 * size_t(contours) + 2)) return name + ": its contours run past it";
    long previous = -1;
    std::vector<unsigned> ends;
    for (int i = 0; i < contours; ++i) {
        const long e = long(g.u16(endPts + 2 * size_t(i)));
        if (e <= previous) return name + ": contour end points not increasing";
        ends.push_back(unsigned(e));
        previous = e;
    }
    const size_t points = size_t(previous) + 1;
    size_t at = endPts + 2 * size_t(contours);
    at += 2 + g.u16(at); // the instructions
    std::vector<std::uint8_t> flags;
    flags.reserve(points);
    while (flags.size() < points) {
        if (!g.holds(at, 1)) return name + ": its flags run past it";
        const std::uint8_t flag = std::uint8_t(g.u8(at++));
        size_t repeat = 0;
        if (flag & 8) {
            if (!g.holds(at, 1)) return name + ": its flags run past it";
            repeat = g.u8(at++);
        }
        for (size_t r = 0; r <= repeat && flags.size() < points; ++r)
            flags.push_back(flag);
    }
    size_t coordinateBytes = 0;
    for (std::uint8_t flag : flags) {
        coordinateBytes += (flag & 2) ? 1 : (flag & 16) ? 0 : 2; // x
        coordinateBytes += (flag & 4) ? 1 : (flag & 32) ? 0 : 2; // y
    }
    if (!g.holds(at, coordinateBytes)) return name + ": its coordinates run past it";
    bound = 0;
    for (int axis = 0; axis < 2; ++axis) { // x, then y: each a run of deltas
        const unsigned shortBit = axis ? 4 : 2, sameBit = axis ? 32 : 16;
        long v = 0;
        for (std::uint8_t flag : flags) {
            if (flag & shortBit) {
                const long d = long(g.u8(at++));
                v += (flag & sameBit) ? d : -d;
            } else if (!(flag & sameBit)) {
                v += g.s16(at);
                at += 2;
            }
            bound = std::max(bound, std::abs(double(std::int16_t(std::uint16_t(v & 0xffff)))));
        }
    }
    // A contour starting off the curve takes its next point as well.
    unsigned first = 0;
    for (unsigned e : ends) {
        if (!(flags[first] & 1) && e == first) return name + ": a one-point contour off the curve";
        first = e + 1;
    }
    return {};
}

// A component: its glyph and the matrix stb applies to that glyph's points (x' = m (a x + c y +
// e), y' = n (b x + d y + f), m and n the lengths of (a, b) and (c, d)).
struct Component {
    unsigned glyph;
    double a = 1, b = 0, c = 0, d = 1, e = 0, f = 0;
};

// A composite glyph's components (stbtt__GetGlyphShapeTT's compound branch).
std::string checkComponents(const Span& g, const Font& f, const std::string& name,
                            std::vector<Component>& parts) {
    size_t at = g.begin + 10;
    for (bool more = true; more;) {
        if (!g.holds(at, 4)) return name + ": its components run past it";
        const unsigned flags = g.u16(at);
        Component p{unsigned(g.u16(at + 2))};
        at += 4;
        if (!(flags & 2)) return name + ": a component placed by matching points";
        const size_t args = (flags & 1) ? 4 : 2;
        const size_t scales = (flags & 8) ? 2 : (flags & 0x40) ? 4 : (flags & 0x80) ? 8 : 0;
        if (!g.holds(at, args + scales)) return name + ": its components run past it";
        p.e = (flags & 1) ? g.s16(at) : double(std::int8_t(g.u8(at)));
        p.f = (flags & 1) ? g.s16(at + 2) : double(std::int8_t(g.u8(at + 1)));
        at += args;
        auto f2dot14 = [&](size_t i) { return g.s16(at + 2 * i) / 16384.0; };
        if (flags & 8)
            p.a = p.d = f2dot14(0);
        else if (flags & 0x40)
            p.a = f2dot14(0), p.d = f2dot14(1);
        else if (flags & 0x80)
            p.a = f2dot14(0), p.b = f2dot14(1), p.c = f2dot14(2), p.d = f2dot14(3);
        at += scales;
        if (p.glyph >= f.numGlyphs) return name + ": a component past the glyph count";
        parts.push_back(p);
        more = flags & 0x20;
    }
    return {};
}

// Glyph g and, depth first, its components. done: each glyph checked, with the largest |x| or
// |y| of its points as stb makes them.
std::string checkGlyph(const Font& f, unsigned g, int depth, std::map<unsigned, double>& done) {
    if (depth > kMaxCompositeDepth)
        return "glyf: components nested deeper than " + std::to_string(kMaxCompositeDepth) +
               " (or in a loop)";
    if (done.count(g)) return {};
    const std::string name = "glyf: glyph " + std::to_string(g);
    Span bytes;
    if (std::string e = glyphBytes(f, g, bytes); !e.empty()) return e;
    if (bytes.begin == bytes.end) return done[g] = 0, std::string();
    if (!bytes.holds(bytes.begin, 10)) return name + ": shorter than its header";
    // The box (stbtt_GetGlyphBox) sizes each glyph's place in the atlas.
    const int x0 = bytes.s16(bytes.begin + 2), y0 = bytes.s16(bytes.begin + 4);
    const int x1 = bytes.s16(bytes.begin + 6), y1 = bytes.s16(bytes.begin + 8);
    const int limit = 4 * int(f.unitsPerEm);
    if (x0 > x1 || y0 > y1 || x0 < -limit || y0 < -limit || x1 > limit || y1 > limit)
        return name + ": its box is out of order or beyond 4 em";
    const int contours = bytes.s16(bytes.begin);
    double bound = 0;
    if (contours > 0) {
        if (std::string e = checkOutline(bytes, contours, name, bound); !e.empty()) return e;
    } else if (contours < 0) {
        std::vector<Component> parts;
        if (std::string e = checkComponents(bytes, f, name, parts); !e.empty()) return e;
        for (const Component& p : parts) {
            if (std::string e = checkGlyph(f, p.glyph, depth + 1, done); !e.empty()) return e;
            // stb turns each transformed point back into 16 bits: a float out of that range is
            // undefined behaviour (UBSan in fuzz_font: 32996 outside 'short').
            const double from = done[p.glyph];
            const double m = std::hypot(p.a, p.b), n = std::hypot(p.c, p.d);
            const double x = m * ((std::abs(p.a) + std::abs(p.c)) * from + std::abs(p.e));
            const double y = n * ((std::abs(p.b) + std::abs(p.d)) * from + std::abs(p.f));
            if (x >= 32767.0 || y >= 32767.0)
                return name + ": a component scaled or moved past 16-bit coordinates";
            bound = std::max({bound, x, y});
        }
    }
    done[g] = bound;
    return {};
}

} // namespace

std::string trueTypeProblem(std::string_view file, const std::vector<CodePointRange>& ranges) {
    Font f;
    f.all = Span{file, 0, file.size()};
    if (std::string e = findTables(f); !e.empty()) return e;
    if (std::string e = checkMetrics(f); !e.empty()) return e;
    std::string problem;
    const size_t map = pickedSubtable(f.cmap, problem);
    if (map == 0) return problem;
    std::map<unsigned, double> done;
    for (const CodePointRange& r : ranges)
        for (unsigned cp = r.first; cp <= r.last; ++cp) {
            const long g = glyphOf(f.cmap, map, cp);
            if (g == -3)
                return "cmap: the search for U+" + hex(cp) +
                       " ends at a segment below it (stb_truetype asserts)";
            if (g == -2)
                return "cmap: a subtable of format " + std::to_string(f.cmap.u16(map)) +
                       ", which stb_truetype does not read";
            if (g < 0) return "cmap: the lookup of U+" + hex(cp) + " leaves the table";
            if (unsigned(g) >= f.numGlyphs)
                return "cmap: U+" + hex(cp) + " maps to glyph " + std::to_string(g) + " of " +
                       std::to_string(f.numGlyphs);
            // stb also draws glyph 0 (.notdef) for a code point the font lacks.
            if (std::string e = checkGlyph(f, unsigned(g), 0, done); !e.empty()) return e;
        }
    return {};
}

} // namespace slerpviz
