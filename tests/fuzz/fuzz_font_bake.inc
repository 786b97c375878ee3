// The body of bakeWithStb and bakeWithImGuiStb: included after one stb_truetype copy, with
// SLERPVIZ_FUZZ_BAKE naming the function (their symbols clash, so each has its own unit).
#include "font/truetype_check.hpp"
#include "fuzz_font_stb.hpp"

#include <vector>

namespace slerpviz::fuzz {

void SLERPVIZ_FUZZ_BAKE(const std::string& font) {
    const auto* data = reinterpret_cast<const unsigned char*>(font.data());
    stbtt_fontinfo info;
    if (!stbtt_InitFont(&info, data, stbtt_GetFontOffsetForIndex(data, 0))) return;
    int ascent = 0, descent = 0, gap = 0;
    stbtt_GetFontVMetrics(&info, &ascent, &descent, &gap);
    std::vector<unsigned char> pixels(1024 * 1024);
    stbtt_pack_context pc;
    if (!stbtt_PackBegin(&pc, pixels.data(), 1024, 1024, 0, 1, nullptr)) return;
    stbtt_PackSetOversampling(&pc, 2, 1); // the panels' horizontal oversampling
    for (const CodePointRange& r : bakedCodePoints()) {
        std::vector<stbtt_packedchar> chars(r.last - r.first + 1);
        stbtt_PackFontRange(&pc, data, 0, 16.0f, int(r.first), int(chars.size()), chars.data());
    }
    stbtt_PackEnd(&pc);
}

} // namespace slerpviz::fuzz
