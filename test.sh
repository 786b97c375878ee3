#!/usr/bin/env bash
# Installs what is missing, builds, and runs the whole test suite with CTest; exits non-zero on any
# failure. This is what CI runs:
#   1. the Release build (preset $SLERPVIZ_PRESET, default "release"): every test;
#   2. the same suite again under AddressSanitizer + UndefinedBehaviorSanitizer (preset "asan");
#   3. the libFuzzer targets (clang): replay of the committed corpus, then 60 s of fuzzing each;
#   4. a build without OSMesa (SLERPVIZ_WITH_OSMESA=OFF, as on Mesa 25.1, which has none): the
#      executable and the CLI tests that check what it says and does without it.
# ./test.sh --quick runs step 1 only.
set -euo pipefail
cd "$(dirname "$0")"
preset="${SLERPVIZ_PRESET:-release}"
quick=0
[ "${1:-}" = "--quick" ] && quick=1

SLERPVIZ_DEPS_EXTRA=hardening ./.ci/deps.sh

step() { printf '\n=== test.sh: %s ===\n' "$*"; }

step "build ($preset)"
cmake --preset "$preset" >/dev/null
cmake --build --preset "$preset"
step "tests ($preset)"
ctest --preset "$preset" -j2

if [ "$quick" = 1 ]; then exit 0; fi

step "build (asan: ASan + UBSan)"
cmake --preset asan >/dev/null
cmake --build --preset asan
step "tests (asan)"
ctest --preset asan -j2

step "fuzzers (clang, libFuzzer)"
cmake -S . -B build/fuzz -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSLERPVIZ_WITH_GL=OFF -DSLERPVIZ_BUILD_BENCHMARKS=OFF \
  -DSLERPVIZ_FUZZ=ON -DSLERPVIZ_SANITIZE=address,undefined,fuzzer-no-link \
  -DSLERPVIZ_FUZZ_SECONDS="${SLERPVIZ_FUZZ_SECONDS:-60}" >/dev/null
# The fuzz targets only: the rest of that tree is built and tested in the steps above.
cmake --build build/fuzz -j2 --target fuzz_rotation fuzz_scene
ctest --test-dir build/fuzz -L fuzz -j2 --output-on-failure

step "build without OSMesa (SLERPVIZ_WITH_OSMESA=OFF)"
cmake -S . -B build/no-osmesa -DCMAKE_BUILD_TYPE=Release -DSLERPVIZ_WITH_OSMESA=OFF \
  -DSLERPVIZ_BUILD_BENCHMARKS=OFF >/dev/null
cmake --build build/no-osmesa -j2 --target slerpviz render_cli_tests cli_bad_input_test
# The tests whose cases change without it (--backend osmesa refused with 69, the help's list, no
# context at all, the output cases on EGL); the rest are those of step 1.
ctest --test-dir build/no-osmesa -j2 --output-on-failure \
  -R 'RenderCli\.(OsMesaIsBuiltInOrSaysItIsNot|NoContext69NamesEachBackend|SequenceFrames)|CliBadInput.*/(render_osmesa_not_built|render_no_gl_at_all|render_no_egl|render_out_)'
