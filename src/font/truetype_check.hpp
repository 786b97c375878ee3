// Whether stb_truetype can be handed a font file. It trusts every offset and count in the file, so
// a damaged font (a loca offset past the glyf table, a cmap subtable past its table) made it read
// out of bounds (139). It bakes the renderer's text (render/text.cpp) and the panels' (ImGui,
// which Debian builds against the same libstb, v1.26); ImGui's own copy, imstb_truetype.h v1.20,
// which an ImGui built from its source compiles, reads the same and is held to it too. This
// checks, with bounds, every byte they read for the code points the program bakes, before either
// bake sees the file. Plain C++ (no stb, no GL), so the fuzz tree builds it.
//
// Why not FreeType: FreeType would read a damaged font safely, but the glyphs are rasterised by
// stb_truetype (Debian's ImGui 1.86 has no FreeType backend, and the renderer's atlas is stb's),
// so a font FreeType accepts could still crash it; what must hold is what stb reads.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace slerpviz {

// The code points baked: the panels' ranges (src/ui/style.cpp) and the renderer's
// (render/text.cpp) together, as [first, last] pairs.
struct CodePointRange {
    unsigned first, last;
};
const std::vector<CodePointRange>& bakedCodePoints();
// The same as ImGui takes glyph ranges: first, last, first, last, ..., 0.
std::vector<unsigned> bakedCodePointList();

// Empty when the file's first font (a TrueType font with glyf outlines, not a collection) can be
// read by stb_truetype for every code point of `ranges`; else what is wrong, in a few words
// ("loca: glyph 36 lies past the end of glyf").
// What it checks: the table directory and every table inside the file; head, hhea, maxp, hmtx,
// loca, glyf and cmap present and long enough; the loca format 0 or 1; ascent above descent; the
// cmap subtable stb_truetype picks (its rule: the last Unicode or Microsoft-Unicode record) of a
// format it reads (0, 4, 6, 12, 13; 2 and the others stop it on an assertion), its lookups of
// each code point inside the subtable and each glyph found < numGlyphs (hmtx is read for it);
// for each such glyph and every glyph its composites name: loca offsets in order and inside glyf,
// the outline's contours, flags and coordinates inside the glyph's bytes, end points increasing,
// a contour that starts off the curve at least two points long (stb reads the next point), its
// box ordered and within 4 em of the origin (ImGui's atlas grows with every box), composites
// with x/y offsets only (point matching is an assertion in stb), inside their bytes, at most
// kMaxCompositeDepth deep (stb recurses into each component; a loop never ended), and whose
// scaled and moved points still fit the 16 bits stb stores them in (a float out of range there
// is undefined behaviour).
std::string trueTypeProblem(std::string_view file, const std::vector<CodePointRange>& ranges);
inline std::string trueTypeProblem(std::string_view file) {
    return trueTypeProblem(file, bakedCodePoints());
}

inline constexpr int kMaxCompositeDepth = 8;

} // namespace slerpviz
