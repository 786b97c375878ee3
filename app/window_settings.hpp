// What the window keeps between runs, in the user's config directory
// ($XDG_CONFIG_HOME/slerpviz/, else ~/.config/slerpviz/): ImGui's imgui.ini and window.json
// (window position and size, fullscreen, UI scale, theme, key editor mode); and where the S
// key's screenshots go. GLFW-free.
#pragma once

#include "scene/theme.hpp"

#include <cstddef>
#include <optional>
#include <string>

namespace slerpviz {

// Window sizes, from --size or window.json: at least 200x150, at most 8192 a side (and no larger
// than the monitor: a saved 16384x16384 would ask the driver for gigabytes).
inline constexpr int kMinWindowWidth = 200, kMinWindowHeight = 150, kMaxWindowSide = 8192;
inline constexpr int kDefaultWindowWidth = 1600, kDefaultWindowHeight = 900;
// window.json and imgui.ini are small: larger ones are ignored, unread.
inline constexpr size_t kMaxSettingsBytes = size_t(1) << 20;

struct WindowSettings {
    int x = -1, y = -1;          // -1: let the window manager place it
    int width = kDefaultWindowWidth, height = kDefaultWindowHeight;
    bool fullscreen = false;     // the window was fullscreen when it closed
    double uiScale = 1.0;
    Theme theme = Theme::Dark;
    int editMode = 0;            // KeyEditMode as int
};

// The config directory (created when missing): $XDG_CONFIG_HOME/slerpviz, else
// $HOME/.config/slerpviz; a relative value is ignored, as the XDG spec says. Empty when neither
// gives one or it cannot be made, in which case nothing is saved and *problem (when given) says
// why, for the note the window prints when it closes.
std::string configDir(std::string* problem = nullptr);

// Missing, unreadable or not a regular file: nullopt (defaults are used). Bad fields are
// ignored one by one.
std::optional<WindowSettings> loadWindowSettings(const std::string& dir);
// Returns an error message, empty on success (written atomically).
std::string saveWindowSettings(const std::string& dir, const WindowSettings& w);

// Where the S key's screenshots go, as XDG says where pictures go: $XDG_PICTURES_DIR, else the
// XDG_PICTURES_DIR line of user-dirs.dirs (in $XDG_CONFIG_HOME, else ~/.config), each followed by
// /slerpviz; else the working directory. Not created here.
std::string screenshotFolder();

// "FOLDER/slerpviz-20261214-162049.png" (local time), with -2, -3... added when a file of that
// name exists.
std::string timestampedScreenshotName(const std::string& folder);

} // namespace slerpviz
