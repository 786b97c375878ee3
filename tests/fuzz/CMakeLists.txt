# libFuzzer targets (clang only: -fsanitize=fuzzer). Each is registered twice: a replay of the
# committed corpus (every input that ever crashed it, plus seeds), and a bounded fuzzing run.
# Configure with clang and -DSLERPVIZ_FUZZ=ON (test.sh does it in build/fuzz).
set(SLERPVIZ_FUZZ_SECONDS 60 CACHE STRING "seconds each fuzzer runs under ctest")
# motion: the motion readers and the reduction (seeds: assets/make_motion.py --frames 5 --joints 3).
foreach(name rotation scene motion)
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  # The libraries are instrumented by SLERPVIZ_SANITIZE=address,undefined,fuzzer-no-link.
  target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(fuzz_${name} PRIVATE slerpviz_scene slerpviz_motion slerpviz_warnings)
  set(corpus ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  add_test(NAME fuzz_${name}_replay COMMAND fuzz_${name} -runs=0 ${corpus})
  # New inputs go to a scratch corpus in the build tree, seeded from the committed one.
  set(scratch ${CMAKE_CURRENT_BINARY_DIR}/scratch_${name})
  add_test(NAME fuzz_${name}_run
           COMMAND sh -c "mkdir -p ${scratch} && exec $<TARGET_FILE:fuzz_${name}> -max_total_time=${SLERPVIZ_FUZZ_SECONDS} -max_len=4096 -artifact_prefix=${CMAKE_CURRENT_BINARY_DIR}/crash_${name}- ${scratch} ${corpus}")
  set_tests_properties(fuzz_${name}_replay fuzz_${name}_run PROPERTIES LABELS fuzz)
  set_tests_properties(fuzz_${name}_run PROPERTIES TIMEOUT ${SLERPVIZ_TIMEOUT_300})
endforeach()

# The font check, and stb_truetype v1.26 and v1.20 on what it lets through (compiled in: the sanitizers
# see their reads). Seeds: patches of DejaVu Sans (corpus/font).
add_executable(fuzz_font fuzz_font.cpp fuzz_font_stb.cpp fuzz_font_imgui.cpp)
target_compile_options(fuzz_font PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_options(fuzz_font PRIVATE -fsanitize=fuzzer,address,undefined)
# Headers only (the implementations are compiled here); third-party, so SYSTEM.
get_target_property(_fuzz_stb_inc PkgConfig::STB INTERFACE_INCLUDE_DIRECTORIES)
get_target_property(_fuzz_imgui_inc PkgConfig::IMGUI INTERFACE_INCLUDE_DIRECTORIES)
target_include_directories(fuzz_font SYSTEM PRIVATE ${_fuzz_stb_inc} ${_fuzz_imgui_inc})
target_link_libraries(fuzz_font PRIVATE slerpviz_font_check slerpviz_warnings)
set(_font_corpus ${CMAKE_CURRENT_SOURCE_DIR}/corpus/font)
add_test(NAME fuzz_font_replay COMMAND fuzz_font -runs=0 ${_font_corpus})
set(_font_scratch ${CMAKE_CURRENT_BINARY_DIR}/scratch_font)
add_test(NAME fuzz_font_run
         COMMAND sh -c "mkdir -p ${_font_scratch} && exec $<TARGET_FILE:fuzz_font> -max_total_time=${SLERPVIZ_FUZZ_SECONDS} -max_len=4096 -artifact_prefix=${CMAKE_CURRENT_BINARY_DIR}/crash_font- ${_font_scratch} ${_font_corpus}")
set_tests_properties(fuzz_font_replay fuzz_font_run PROPERTIES LABELS fuzz)
set_tests_properties(fuzz_font_run PROPERTIES TIMEOUT ${SLERPVIZ_TIMEOUT_300})
