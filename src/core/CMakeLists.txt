# The math of the lesson: GLM and the standard library only. No GL, window or UI here.
add_library(slerpviz_core STATIC
  rotation.cpp
  parse_number.cpp
  interpolate.cpp
  measures.cpp
  sequence.cpp
  slerp_batch.cpp)
# The batch SLERP's vector code: sqrt without its errno branch, selects that may compute both
# sides (without -fno-trapping-math GCC keeps them as branches and does not vectorise: measured),
# and no fused multiply-add, so that every machine (and each run-time variant) gives the same bits.
set_source_files_properties(slerp_batch.cpp PROPERTIES COMPILE_OPTIONS
                            "-fno-math-errno;-fno-trapping-math;-ffp-contract=off")
target_include_directories(slerpviz_core PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_compile_definitions(slerpviz_core PUBLIC GLM_ENABLE_EXPERIMENTAL GLM_FORCE_CTOR_INIT)
target_link_libraries(slerpviz_core PUBLIC glm::glm PRIVATE slerpviz_io slerpviz_warnings)
