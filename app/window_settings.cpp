// window.json and the config directory (see window_settings.hpp).
#include "window_settings.hpp"

#include "io/files.hpp"
#include "io/quote.hpp"
#include "scene/scene_io.hpp"

#include <nlohmann/json.hpp>

#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace slerpviz {

namespace {

// An environment variable holding an absolute path; empty when unset, empty or relative.
std::string absoluteEnv(const char* name) {
    const char* v = std::getenv(name);
    return v && v[0] == '/' ? std::string(v) : std::string();
}

} // namespace

std::string configDir(std::string* problem) {
    std::filesystem::path dir;
    if (std::string x = absoluteEnv("XDG_CONFIG_HOME"); !x.empty())
        dir = std::filesystem::path(x) / "slerpviz";
    else if (std::string h = absoluteEnv("HOME"); !h.empty())
        dir = std::filesystem::path(h) / ".config" / "slerpviz";
    if (dir.empty()) {
        if (problem) *problem = "neither XDG_CONFIG_HOME nor HOME is an absolute path";
        return {};
    }
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec || !std::filesystem::is_directory(dir)) {
        if (problem)
            *problem = "cannot make the folder " + shownPath(dir.string()) + " (" +
                       (ec ? ec.message() : std::string("not a folder")) + ")";
        return {};
    }
    return dir.string();
}

std::optional<WindowSettings> loadWindowSettings(const std::string& dir) {
    if (dir.empty()) return std::nullopt;
    const InputFile in = readInputFile((std::filesystem::path(dir) / "window.json").string(), kMaxSettingsBytes);
    if (!in.ok) return std::nullopt;
    const nlohmann::json j = nlohmann::json::parse(in.bytes, nullptr, false);
    if (!j.is_object()) return std::nullopt;
    WindowSettings w;
    auto getInt = [&](const char* key, int& v, int lo, int hi) {
        if (j.contains(key) && j[key].is_number_integer()) {
            const auto n = j[key].get<long long>();
            if (n >= lo && n <= hi) v = int(n);
        }
    };
    getInt("x", w.x, -100000, 100000);
    getInt("y", w.y, -100000, 100000);
    getInt("width", w.width, kMinWindowWidth, kMaxWindowSide);
    getInt("height", w.height, kMinWindowHeight, kMaxWindowSide);
    getInt("edit_mode", w.editMode, 0, 1000); // a KeyEditMode: the window takes only those it has
    if (j.contains("ui_scale") && j["ui_scale"].is_number()) {
        const double s = j["ui_scale"].get<double>();
        if (s >= 0.5 && s <= 4.0) w.uiScale = s;
    }
    // "high_contrast": true is what builds before themes saved for that theme.
    if (j.contains("high_contrast") && j["high_contrast"].is_boolean() && j["high_contrast"].get<bool>())
        w.theme = Theme::HighContrast;
    if (j.contains("theme") && j["theme"].is_string())
        if (const auto t = parseTheme(j["theme"].get<std::string>())) w.theme = *t;
    if (j.contains("fullscreen") && j["fullscreen"].is_boolean()) w.fullscreen = j["fullscreen"].get<bool>();
    return w;
}

std::string saveWindowSettings(const std::string& dir, const WindowSettings& w) {
    if (dir.empty()) return "no config directory";
    nlohmann::json j = {{"x", w.x},
                        {"y", w.y},
                        {"width", w.width},
                        {"height", w.height},
                        {"ui_scale", w.uiScale},
                        {"fullscreen", w.fullscreen},
                        {"theme", themeName(w.theme)},
                        {"edit_mode", w.editMode}};
    return writeFileAtomic((std::filesystem::path(dir) / "window.json").string(), j.dump(2) + "\n");
}

namespace {

// The value of XDG_PICTURES_DIR in user-dirs.dirs: a line XDG_PICTURES_DIR="$HOME/Pictures" or
// ="/abs/path" (the two forms xdg-user-dirs writes; "$HOME" is the only variable it expands).
std::string picturesDirFromUserDirs() {
    std::filesystem::path file;
    const std::string home = absoluteEnv("HOME");
    if (std::string x = absoluteEnv("XDG_CONFIG_HOME"); !x.empty())
        file = std::filesystem::path(x) / "user-dirs.dirs";
    else if (!home.empty())
        file = std::filesystem::path(home) / ".config" / "user-dirs.dirs";
    else
        return {};
    const InputFile in = readInputFile(file.string(), kMaxSettingsBytes);
    if (!in.ok) return {};
    std::istringstream lines(in.bytes);
    const std::string key = "XDG_PICTURES_DIR=\"";
    for (std::string line; std::getline(lines, line);) {
        const size_t start = line.find_first_not_of(" \t");
        if (start == std::string::npos || line.compare(start, key.size(), key) != 0) continue;
        const size_t end = line.rfind('"');
        if (end <= start + key.size() - 1) continue;
        std::string value = line.substr(start + key.size(), end - start - key.size());
        if (value.rfind("$HOME", 0) == 0) {
            if (home.empty()) return {};
            value = home + value.substr(5);
        }
        if (!value.empty() && value[0] == '/') return value;
    }
    return {};
}

} // namespace

std::string screenshotFolder() {
    std::string pictures;
    if (const char* x = std::getenv("XDG_PICTURES_DIR"); x && *x)
        pictures = x;
    else
        pictures = picturesDirFromUserDirs();
    if (pictures.empty()) return ".";
    return (std::filesystem::path(pictures) / "slerpviz").string();
}

std::string timestampedScreenshotName(const std::string& folder) {
    const std::time_t now = std::time(nullptr);
    std::tm tm{};
    localtime_r(&now, &tm);
    char stamp[32];
    std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", &tm);
    const std::filesystem::path dir(folder);
    std::string name = (dir / (std::string("slerpviz-") + stamp + ".png")).string();
    for (int i = 2; std::filesystem::exists(name) && i < 1000; ++i)
        name =
            (dir / (std::string("slerpviz-") + stamp + "-" + std::to_string(i) + ".png")).string();
    return name;
}

} // namespace slerpviz
