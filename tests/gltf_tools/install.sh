#!/usr/bin/env bash
# Installs the real glTF tools of tests/gltf_tools (the Khronos glTF-Validator and three.js, label
# tools) into build/gltf_tools/node_modules, exactly the versions of package-lock.json
# (tests/support/npm_ci.sh: again only when the lock file changed). Usage: tests/gltf_tools/install.sh SOURCE_DIR.
# Exit 77 without node or npm (CI: 1).
set -euo pipefail
src="${1:?usage: install.sh SOURCE_DIR}"
for tool in node npm; do
  if ! command -v "$tool" >/dev/null; then
    echo "glTF tools tests: $tool not found (./.ci/deps.sh installs it with SLERPVIZ_DEPS_EXTRA=web)" >&2
    [ -n "${CI:-}" ] && exit 1
    exit 77
  fi
done
"$src/tests/support/npm_ci.sh" "$src/tests/gltf_tools" "$src/build/gltf_tools" three
