// The one font of the program: the renderer's text (text.hpp) and the panels (src/ui) both draw
// with the file found here, once per process, through fontconfig.
#pragma once

#include <string>

namespace slerpviz {

struct FontChoice {
    std::string path;    // a TrueType file stb_truetype reads; empty when none is usable
    std::string problem; // when path is empty: what was tried, why it failed, and what to do
};

// $SLERPVIZ_FONT when set (used as it is or refused, never replaced); else fontconfig's
// "DejaVu Sans"; else fontconfig's best sans-serif match, if it is a TrueType file (index 0)
// that stb_truetype can read.
FontChoice lookUpFont(const std::string& overridePath);

// lookUpFont($SLERPVIZ_FONT), looked up at the first call.
const FontChoice& defaultFont();

} // namespace slerpviz
