# User state and its file format (JSON). Depends on core only: no GL.
add_library(slerpviz_scene STATIC scene.cpp scene_io.cpp scene_rules.cpp presets.cpp csv_export.cpp
            readout_numbers.cpp number_band.cpp deck.cpp
            keyframe_edit.cpp)
target_link_libraries(slerpviz_scene PUBLIC slerpviz_core slerpviz_io nlohmann_json::nlohmann_json
                      PRIVATE slerpviz_warnings)
