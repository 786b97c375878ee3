#!/usr/bin/env bash
# Per-frame cost of `slerpviz render --frames`: wall time of the whole run (start-up included)
# divided by the frames, the median of RUNS runs, and the phase breakdown (SLERPVIZ_TIMING=1) of
# the median run. A benchmark, not a test: it prints figures and judges nothing.
#
# Usage: tests/bench/render/frames_bench.sh [SLERPVIZ] [-- EXTRA RENDER FLAGS]
#   env: SIZE (1920x1080), FRAMES (60), RUNS (5), OUT_DIR (a fresh temporary directory),
#        PANELS (0; 1: with the ImGui panels, i.e. without --no-ui)
#   e.g. SIZE=1280x720 tests/bench/render/frames_bench.sh build/release/app/slerpviz -- --msaa 0
# Or: cmake --build BUILD --target bench_frames
set -euo pipefail

exe=${1:-build/release/app/slerpviz}
shift || true
[ "${1:-}" = "--" ] && shift
size=${SIZE:-1920x1080}
frames=${FRAMES:-60}
runs=${RUNS:-5}
ui=(--no-ui)
[ "${PANELS:-0}" = 1 ] && ui=()
[ -x "$exe" ] || { echo "frames_bench: no executable at $exe" >&2; exit 66; }
out=${OUT_DIR:-$(mktemp -d "${TMPDIR:-/tmp}/slerpviz-frames-bench-XXXXXX")}
mkdir -p "$out"
if [ -z "${OUT_DIR:-}" ]; then trap 'rm -rf "$out"' EXIT; fi

echo "slerpviz render ${ui[*]:-(panels)} --size $size --frames $frames${*:+ $*} ($runs runs, $(nproc) cores, LP_NUM_THREADS=${LP_NUM_THREADS:-default})"
"$exe" render "${ui[@]}" --size "$size" --frames 2 "$@" --out "$out/warm_{04}.png" # warm-up: caches, page cache
results=()
for ((r = 0; r < runs; r++)); do
    t0=$(date +%s%N)
    phases=$(SLERPVIZ_TIMING=1 "$exe" render "${ui[@]}" --size "$size" --frames "$frames" "$@" --out "$out/f_{04}.png" 2>&1 >/dev/null | grep 'ms per frame' || true)
    t1=$(date +%s%N)
    ms=$(awk -v a="$t0" -v b="$t1" -v n="$frames" 'BEGIN { printf "%.2f", (b - a) / 1e6 / n }')
    results+=("$ms|$phases")
    echo "  run $((r + 1)): $ms ms/frame (whole process)"
done
median=$(printf '%s\n' "${results[@]}" | sort -t'|' -k1,1 -g | sed -n "$(((runs + 1) / 2))p")
echo "median: ${median%%|*} ms/frame, wall of the whole run / $frames frames"
echo "its phases: ${median#*|}"
echo "frame size: $(du -b "$out/f_0000.png" | cut -f1) bytes"
