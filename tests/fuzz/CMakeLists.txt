# libFuzzer targets (clang only: -fsanitize=fuzzer). Each is registered twice: a replay of the
# committed corpus (every input that ever crashed it, plus seeds), and a bounded fuzzing run.
# Configure with clang and -DSLERPVIZ_FUZZ=ON (test.sh does it in build/fuzz).
set(SLERPVIZ_FUZZ_SECONDS 60 CACHE STRING "seconds each fuzzer runs under ctest")
foreach(name rotation scene)
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  # The libraries are instrumented by SLERPVIZ_SANITIZE=address,undefined,fuzzer-no-link.
  target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(fuzz_${name} PRIVATE slerpviz_scene slerpviz_warnings)
  set(corpus ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  add_test(NAME fuzz_${name}_replay COMMAND fuzz_${name} -runs=0 ${corpus})
  # New inputs go to a scratch corpus in the build tree, seeded from the committed one.
  set(scratch ${CMAKE_CURRENT_BINARY_DIR}/scratch_${name})
  add_test(NAME fuzz_${name}_run
           COMMAND sh -c "mkdir -p ${scratch} && exec $<TARGET_FILE:fuzz_${name}> -max_total_time=${SLERPVIZ_FUZZ_SECONDS} -max_len=4096 -artifact_prefix=${CMAKE_CURRENT_BINARY_DIR}/crash_${name}- ${scratch} ${corpus}")
  set_tests_properties(fuzz_${name}_replay fuzz_${name}_run PROPERTIES LABELS fuzz)
  set_tests_properties(fuzz_${name}_run PROPERTIES TIMEOUT ${SLERPVIZ_TIMEOUT_300})
endforeach()
