// libFuzzer target: the scene-file loader. Any byte string either loads into a valid state (which
// then round-trips through sceneToJson) or fails with a message and exit code 65.
#include "scene/scene_io.hpp"

#include <cstdint>
#include <cstdlib>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    const slerpviz::SceneLoad load = slerpviz::parseScene(text);
    if (!load.ok) {
        if (load.error.empty() || load.exitCode != 65) std::abort();
        return 0;
    }
    if (!slerpviz::validateSequence(load.state.sequence).empty()) std::abort();
    const slerpviz::SceneLoad again = slerpviz::parseScene(slerpviz::sceneToJson(load.state));
    if (!again.ok || again.state.sequence.keys.size() != load.state.sequence.keys.size()) std::abort();
    return 0;
}
