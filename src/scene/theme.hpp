// The colour themes of the window, `slerpviz render` and the panels: dark (the default), light
// (dark text on white, for slides and bright rooms) and high contrast (white and yellow on
// black). One name table serves the --theme flag, the scene file's view.theme, window.json and
// every message that lists the names. No GL, no ImGui: the colours are in render/palette.hpp.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <utility>

namespace slerpviz {

enum class Theme { Dark, Light, HighContrast };

inline constexpr std::array<std::pair<const char*, Theme>, 3> kThemeNames{
    {{"dark", Theme::Dark}, {"light", Theme::Light}, {"high-contrast", Theme::HighContrast}}};

inline const char* themeName(Theme t) {
    for (const auto& [name, value] : kThemeNames)
        if (value == t) return name;
    return "dark";
}

inline std::optional<Theme> parseTheme(std::string_view name) {
    for (const auto& [n, value] : kThemeNames)
        if (name == n) return value;
    return std::nullopt;
}

// "dark, light or high-contrast" (quote "\"": "\"dark\", \"light\" or \"high-contrast\"").
inline std::string themeNameList(const char* quote = "") {
    std::string out;
    for (size_t i = 0; i < kThemeNames.size(); ++i) {
        if (i > 0) out += i + 1 == kThemeNames.size() ? " or " : ", ";
        out += quote;
        out += kThemeNames[i].first;
        out += quote;
    }
    return out;
}

} // namespace slerpviz
