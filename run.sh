#!/usr/bin/env bash
# Installs what is missing, builds a Release build, and opens the visualizer on the default lesson.
# With no display, renders the default lesson headless and says where the PNG is.
# Extra arguments go to slerpviz, e.g. ./run.sh --scene assets/lessons/form5_departs.json, or
# ./run.sh --deck assets/lessons/lecture.json (the lecture as a lesson deck).
# ./run.sh --web builds the web page instead (emscripten) and serves it on 127.0.0.1 (PORT, default
# 8000), printing the address; build/web/site is then a static site to copy to any web server.
set -euo pipefail
cd "$(dirname "$0")"

if [ "${1:-}" = "--web" ]; then
  SLERPVIZ_DEPS_EXTRA=web ./.ci/deps.sh
  cmake --preset web >/dev/null
  cmake --build --preset web
  port="${PORT:-8000}"
  echo "run.sh: the web page is at http://127.0.0.1:$port/ (Ctrl-C stops the server)"
  echo "run.sh: a lesson by its address: http://127.0.0.1:$port/?scene=lessons/q_vs_minus_q.json"
  exec python3 -m http.server "$port" --bind 127.0.0.1 --directory build/web/site
fi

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
