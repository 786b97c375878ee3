#!/usr/bin/env bash
# Installs what is missing, builds a Release build, and opens the visualizer on the default lesson.
# With no display, renders the default lesson headless and says where the PNG is.
# Extra arguments go to slerpviz, e.g. ./run.sh --scene assets/lessons/form5_departs.json, or
# ./run.sh --deck assets/lessons/lecture.json (the lecture as a lesson deck).
set -euo pipefail
cd "$(dirname "$0")"

./.ci/deps.sh
cmake --preset release >/dev/null
cmake --build --preset release
exe=build/release/app/slerpviz
lesson=assets/lessons/default.json

# The default lesson, unless the arguments open a scene or a deck of their own.
lessonArgs=(--scene "$lesson")
for a in "$@"; do
  case "$a" in --scene|--scene=*|--deck|--deck=*) lessonArgs=() ;; esac
done
if [ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ]; then
  exec "$exe" "${lessonArgs[@]}" "$@"
fi
out="$PWD/build/release/default_lesson.png"
echo "run.sh: no display (DISPLAY is not set): rendering the default lesson headless instead."
"$exe" render --scene "$lesson" --size 1280x720 --out "$out"
echo "run.sh: wrote $out"
echo "run.sh: for the window, run on a desktop, or: xvfb-run -a ./run.sh"
