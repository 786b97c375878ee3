# Sanitizer build only: the leak canary must be caught despite tests/sanitizer/lsan.supp.
add_executable(leak_canary leak_canary.cpp)
add_test(NAME lsan_canary_is_caught COMMAND leak_canary)
set_tests_properties(lsan_canary_is_caught PROPERTIES
  LABELS sanitizer
  # Caught means: LeakSanitizer's report, naming our function (not merely a non-zero exit).
  PASS_REGULAR_EXPRESSION "LeakSanitizer: detected memory leaks.*leakOnPurpose"
  ENVIRONMENT "ASAN_OPTIONS=detect_leaks=1:intercept_tls_get_addr=0;LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp")
