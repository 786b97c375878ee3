#!/usr/bin/env bash
# A step of ./test.sh before the tests (not a test: a build is not a test): builds the web site
# (preset "web", emscripten, into build/web) and installs the browser driver (puppeteer-core, no
# browser download: Debian's chromium is used) and a PNG reader (pngjs) into build/web/node,
# exactly the versions of tests/web/package-lock.json (npm ci). They are installed again only
# when the lock file changed, so a second run needs no network; npm's cache (~/.npm) serves a
# reinstall offline. Exits 77 when emscripten, chromium or node is missing (the web tests then
# skip), except under CI, where a missing tool is a failure.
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
"$src/tests/support/npm_ci.sh" "$src/tests/web" "$src/build/web/node" puppeteer-core
