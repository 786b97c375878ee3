// libFuzzer target: the font check (font/truetype_check.hpp), and for every font it lets through,
// stb_truetype as the program bakes with it (libstb's v1.26) and as ImGui ships it
// (imstb_truetype.h, v1.20), compiled in here so that the sanitizers see their reads. An input that
// begins like a TrueType font is the font; any other is a list of 5-byte patches (a 32-bit offset,
// modulo the size, and a byte) applied to DejaVu Sans, so that the mutations land in a whole font's
// tables.
#include "font/truetype_check.hpp"
#include "fuzz_font_stb.hpp"

#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

namespace {
const std::string& dejaVu() {
    static const std::string font = [] {
        std::ifstream in("/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf", std::ios::binary);
        std::ostringstream ss;
        ss << in.rdbuf();
        return ss.str();
    }();
    if (font.empty()) std::abort(); // fonts-dejavu-core is a build dependency
    return font;
}
} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    std::string font;
    const bool whole =
        size >= 4 && ((data[0] == 0 && data[1] == 1 && data[2] == 0 && data[3] == 0) ||
                      (data[0] == 't' && data[1] == 'r' && data[2] == 'u' && data[3] == 'e'));
    if (whole) {
        font.assign(reinterpret_cast<const char*>(data), size);
    } else {
        font = dejaVu();
        for (size_t i = 0; i + 5 <= size; i += 5) {
            const std::uint32_t at = std::uint32_t(data[i]) << 24 |
                                     std::uint32_t(data[i + 1]) << 16 |
                                     std::uint32_t(data[i + 2]) << 8 | data[i + 3];
            font[at % font.size()] = char(data[i + 4]);
        }
    }
    if (!slerpviz::trueTypeProblem(font).empty()) return 0;
    slerpviz::fuzz::bakeWithStb(font);
    slerpviz::fuzz::bakeWithImGuiStb(font);
    return 0;
}
