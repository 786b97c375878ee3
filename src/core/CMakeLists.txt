# The math of the lesson: GLM and the standard library only. No GL, window or UI here.
add_library(slerpviz_core STATIC
  rotation.cpp
  parse_number.cpp
  interpolate.cpp
  measures.cpp
  sequence.cpp)
target_include_directories(slerpviz_core PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_compile_definitions(slerpviz_core PUBLIC GLM_ENABLE_EXPERIMENTAL GLM_FORCE_CTOR_INIT)
target_link_libraries(slerpviz_core PUBLIC glm::glm PRIVATE slerpviz_io slerpviz_warnings)
