#!/usr/bin/env bash
# Installs what is missing, builds, and runs the whole test suite with CTest.
# Exits non-zero on any failure. Preset: release (default), or e.g. SLERPVIZ_PRESET=asan ./test.sh
set -euo pipefail
cd "$(dirname "$0")"
preset="${SLERPVIZ_PRESET:-release}"

./.ci/deps.sh
cmake --preset "$preset" >/dev/null
cmake --build --preset "$preset"
ctest --preset "$preset" -j2 "$@"
