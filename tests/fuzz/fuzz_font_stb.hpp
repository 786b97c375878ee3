// The two stb_truetype versions (libstb's, ImGui's bundled one), each in its own translation unit
// (their names are the same).
#pragma once

#include <string>

namespace slerpviz::fuzz {
void bakeWithStb(const std::string& font);      // stb_truetype.h (libstb-dev)
void bakeWithImGuiStb(const std::string& font); // imstb_truetype.h (libimgui-dev)
} // namespace slerpviz::fuzz
