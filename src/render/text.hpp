// Text for the graph's labels and legend, without ImGui (so --no-ui images have labels too):
// the program's font (font_lookup.hpp: DejaVu Sans through fontconfig) baked by stb_truetype into
// an 8-bit atlas per pixel size. GL-free: the renderer uploads the atlas and draws the quads.
#pragma once

#include <string>
#include <vector>

namespace slerpviz {

struct GlyphQuad {
    float x0, y0, x1, y1; // pixels, y down
    float u0, v0, u1, v1;
};

struct FontAtlas {
    float pixelSize = 0.0f;
    int width = 0, height = 0;
    std::vector<unsigned char> pixels; // width * height coverage values
    std::vector<unsigned char> packed; // stbtt_packedchar records, kept opaque here
    float ascent = 0.0f;               // pixels above the baseline
};

// Throws std::runtime_error naming the font file when it cannot be read or parsed.
FontAtlas bakeFont(const std::string& ttfPath, float pixelSize);

// Quads of a UTF-8 string whose pen starts at (x, baseline). Returns the advance width.
float layoutText(const FontAtlas& atlas, const std::string& utf8, float x, float baseline,
                 std::vector<GlyphQuad>* out);

} // namespace slerpviz
