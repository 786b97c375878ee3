#!/usr/bin/env bash
# CTest fixture of the web tests (label "web"): builds the web site (preset "web", emscripten) and
# installs the browser driver (puppeteer-core, no browser download: Debian's chromium is used)
# and a PNG reader (pngjs) from npm into build/web/node. Exits 77 (skipped) when emscripten,
# chromium or node is missing, except under CI, where a missing tool is a failure.
#   build_site.sh SOURCE_DIR
set -euo pipefail
src="$1"
missing=()
for tool in emcc chromium node npm; do command -v "$tool" >/dev/null || missing+=("$tool"); done
if [ ${#missing[@]} -gt 0 ]; then
  echo "web tests: ${missing[*]} not found (./.ci/deps.sh installs them with SLERPVIZ_DEPS_EXTRA=web)" >&2
  [ -n "${CI:-}" ] && exit 1
  exit 77
fi
cd "$src"
cmake --preset web >/dev/null
cmake --build --preset web
node_dir="$src/build/web/node"
if ! [ -d "$node_dir/node_modules/puppeteer-core" ] || ! [ -d "$node_dir/node_modules/pngjs" ]; then
  mkdir -p "$node_dir"
  # The versions the tests were written against; no browser is downloaded by puppeteer-core.
  (cd "$node_dir" && [ -f package.json ] || echo '{"private": true}' > package.json)
  npm install --prefix "$node_dir" --no-audit --no-fund --silent puppeteer-core@24 pngjs@7
fi
