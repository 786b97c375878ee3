// The flags that choose and edit the scene, declared, checked and applied here once for every
// command (window, render, sample, report): one set of names, help texts, ranges and rules, and
// one set of defaults, the scene's own (SceneState). A flag not given leaves what the --scene
// file says, else what the default scene says.
//
// The rules: --p sets the first key's rotation and --q the last key's (on a sequence the keys
// between stay, and h stays a time); --h must lie in the scene's range ([0, 1] for two keys,
// [-0.5, 1.5] turning extrapolation on; the key times for a sequence); --method (repeatable)
// replaces the scene's methods; --shortest / --as-given set the path.
//
// The display flags, which the window and `render` share: --size (a range per command, see
// SizeRule), --theme, --ui-scale, --tab, --strip, --views, --numbers. A flag both commands take goes here,
// once.
#pragma once

#include "cli_common.hpp"

#include "scene/deck.hpp"
#include "scene/scene.hpp"
#include "scene/scene_io.hpp"

#include <CLI/CLI.hpp>

#include <optional>
#include <string>
#include <vector>

namespace slerpviz {

// Which of the shared flags a command takes.
struct SceneFlagSet {
    bool h = true;                  // --h (sample samples all of h: it has none)
    const SizeRule* size = nullptr; // set: the display flags, with this --size rule
    // --method's default as --help says it when there is no scene file (null: SceneState's);
    // report takes all ten.
    const char* methodsDefault = nullptr;
};

struct SceneFlags {
    // As given (filled by CLI11).
    std::string scenePath, pText, qText;
    std::optional<double> h;
    std::vector<std::string> methodNames;
    bool shortest = false, asGiven = false;
    std::string sizeText, themeName, tabName;
    std::optional<double> uiScale;
    std::optional<int> strip;
    std::string viewsText, numbersText;
    const SizeRule* sizeRule = nullptr; // the display flags were declared, with this --size rule
    // Checked (by checkSceneFlags).
    std::vector<Method> methods; // empty: not given
    int width = 0, height = 0;   // --size, else the rule's default
    std::optional<Theme> theme;
    std::optional<ReadoutsTab> tab;
    std::optional<ViewSet> views; // --views: the views shown, the panels left as they are
    std::optional<std::vector<Readout>> band; // --numbers (empty list: "default", defaultBand)
};

// Declares the flags of `set` on app, filling f.
void addSceneFlags(CLI::App& app, SceneFlags& f, const SceneFlagSet& set);

// The checks that need no file (--size, --theme, --tab, --ui-scale, --strip, --views, --method, a finite
// --h), right after parsing: -1 to go on, else the exit code (the message printed).
int checkSceneFlags(const char* cmd, const CLI::App& app, SceneFlags& f);

// The --scene file's lesson over s (the room settings s holds are kept where the file does not
// set them; which it set goes to *room), then every flag given. -1 to go on, else the exit code.
int buildScene(const char* cmd, const CLI::App& app, const SceneFlags& f, SceneState& s,
               RoomFields* room = nullptr);

// The room's flags alone (--theme, --ui-scale, --strip is not one), for a deck's scenes.
void applyRoomFlags(const SceneFlags& f, SceneState& s);

// The first flag given that makes one scene (--scene, --p, --q, --h, --method, --shortest,
// --as-given, --strip, --views, --numbers), or nullptr: a deck is its own lesson, and these do not go with --deck.
const char* lessonFlagGiven(const CLI::App& app);

} // namespace slerpviz
