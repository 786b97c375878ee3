// The writers the command line does not reach, for the fault-injection test: the scene file (the
// window's Save) and window.json (written when the window closes).
//   fault_writer scene FILE      saveSceneFile(FILE, a default scene)
//   fault_writer settings DIR    saveWindowSettings(DIR, defaults)
#include "scene/scene_io.hpp"
#include "window_settings.hpp"

#include <cstdio>
#include <cstring>

int main(int argc, char** argv) {
    if (argc != 3) return 64;
    std::string err;
    if (std::strcmp(argv[1], "scene") == 0) err = slerpviz::saveSceneFile(argv[2], slerpviz::SceneState{});
    else if (std::strcmp(argv[1], "settings") == 0) err = slerpviz::saveWindowSettings(argv[2], slerpviz::WindowSettings{});
    else return 64;
    if (!err.empty()) {
        std::fprintf(stderr, "fault_writer: %s\n", err.c_str());
        return 73;
    }
    return 0;
}
