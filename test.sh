#!/usr/bin/env bash
# Installs what is missing, builds, and runs the whole test suite with CTest; exits non-zero on any
# failure. This is what CI runs:
#   1. the Release build (preset $SLERPVIZ_PRESET, default "release") and the web build (preset
#      "web", emscripten, with the browser driver pinned by tests/web/package-lock.json): every
#      test, the web page's in headless Chromium included (label web);
#   2. the same suite again under AddressSanitizer + UndefinedBehaviorSanitizer (preset "asan"),
#      built without OSMesa (SLERPVIZ_WITH_OSMESA=OFF): the configuration of Mesa 25.1 and later,
#      whose cases (--backend osmesa refused with 69, EGL alone) run there, while step 1 tests both;
#   3. the libFuzzer targets (clang): replay of the committed corpus, then 40 s of fuzzing each.
# ./test.sh --quick runs step 1 only.
set -euo pipefail
cd "$(dirname "$0")"
preset="${SLERPVIZ_PRESET:-release}"
quick=0
[ "${1:-}" = "--quick" ] && quick=1

SLERPVIZ_DEPS_EXTRA="hardening web" ./.ci/deps.sh

step() { printf '\n=== test.sh: %s ===\n' "$*"; }

step "build ($preset)"
cmake --preset "$preset" >/dev/null
cmake --build --preset "$preset"
# The web site and its browser driver, for the web tests of step 1 (a build, not a test).
step "build (web: emscripten, and the browser driver from tests/web/package-lock.json)"
tests/web/build_site.sh "$PWD" || { rc=$?; [ "$rc" = 77 ] || exit "$rc"; echo "test.sh: the web tests will be skipped"; }
# The glTF-Validator and three.js for the tools tests (label tools), from tests/gltf_tools/package-lock.json.
step "install (glTF tools: gltf-validator and three from tests/gltf_tools/package-lock.json)"
tests/gltf_tools/install.sh "$PWD" || { rc=$?; [ "$rc" = 77 ] || exit "$rc"; echo "test.sh: the glTF tools tests will be skipped"; }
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
  -DSLERPVIZ_FUZZ_SECONDS="${SLERPVIZ_FUZZ_SECONDS:-40}" >/dev/null
# The fuzz targets only: the rest of that tree is built and tested in the steps above.
cmake --build build/fuzz -j2 --target fuzz_rotation fuzz_scene fuzz_font fuzz_motion
ctest --test-dir build/fuzz -L fuzz -j2 --output-on-failure
