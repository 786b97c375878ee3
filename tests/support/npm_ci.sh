#!/usr/bin/env bash
# npm ci of a test folder's package.json and package-lock.json into NODE_DIR: exactly the locked
# versions, and again only when the lock file changed or MODULE is missing, so that a second run
# needs no network (npm's cache serves a first one offline where it can).
# Usage: npm_ci.sh PACKAGE_DIR NODE_DIR MODULE (the web tests and the glTF tools tests use it).
set -euo pipefail
pkg="${1:?usage: npm_ci.sh PACKAGE_DIR NODE_DIR MODULE}" node_dir="${2:?}" module="${3:?}"
lock="$pkg/package-lock.json"
if ! cmp -s "$lock" "$node_dir/installed-lock.json" || ! [ -d "$node_dir/node_modules/$module" ]; then
  mkdir -p "$node_dir"
  cp "$pkg/package.json" "$lock" "$node_dir/"
  npm ci --prefix "$node_dir" --no-audit --no-fund --silent --prefer-offline
  cp "$lock" "$node_dir/installed-lock.json"
fi
