# Motion files (BVH, glTF 2.0 through Debian's tinygltf) and keyframe reduction measured against
# the captured frames. Core's math and io's bounded reader; no GL, no UI.
find_package(TinyGLTF REQUIRED) # Debian's libtinygltf-dev (.ci/deps.sh)
add_library(slerpviz_motion STATIC motion_file.cpp bvh_reader.cpp gltf_reader.cpp reduction.cpp
            motion_export.cpp)
target_include_directories(slerpviz_motion PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(slerpviz_motion PUBLIC slerpviz_core PRIVATE slerpviz_io TinyGLTF::TinyGLTF
                      slerpviz_warnings)
