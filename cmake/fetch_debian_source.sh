#!/usr/bin/env bash
# A build step of the web target only: the sources of a library whose Debian -dev package ships
# x86 code (Dear ImGui's libimgui-dev: headers and libimgui.a; libdeflate-dev), from Debian's
# source package of the same version as the installed -dev package, through apt-get source.
# The user's apt configuration is left alone: the deb-src entries (the same Debian archives the
# machine's own apt sources name), apt's state and its cache live in a private folder inside
# the build tree; the downloaded package is cached in ~/.cache/slerpviz (XDG_CACHE_HOME).
#   fetch_debian_source.sh DEV_PACKAGE CHECK_FILE OUT_DIR  ->  OUT_DIR/src/ (CHECK_FILE in it)
# e.g. fetch_debian_source.sh libimgui-dev imgui.cpp build/web/imgui-source
set -euo pipefail
dev="$1"
check="$2"
out="$3"
work="$out/apt"
mkdir -p "$work/etc/sources.list.d" "$work/etc/preferences.d" "$work/state/lists/partial" \
         "$work/cache/archives/partial"

source="$(dpkg-query -W -f='${source:Package}' "$dev" 2>/dev/null || true)"
version="$(dpkg-query -W -f='${source:Version}' "$dev" 2>/dev/null || true)"
if [ -z "$version" ] || [ -z "$source" ]; then
  echo "fetch_debian_source: $dev is not installed (run ./.ci/deps.sh)" >&2
  exit 1
fi

# The downloaded source package (.dsc and its tarballs) is kept in the user's cache, outside the
# build tree: a second build, or one after `rm -rf build`, unpacks it from there with no network.
cache="${XDG_CACHE_HOME:-$HOME/.cache}/slerpviz/debian-source/${source}_${version}"
unpack_cached() {
  rm -rf "$out/download" "$out/src"
  mkdir -p "$out/download"
  local dsc
  dsc="$(find "$cache" -maxdepth 1 -name '*.dsc' | head -n 1)"
  [ -n "$dsc" ] || return 1
  # --no-check: apt verified these files against the archive's signed index when it fetched them.
  dpkg-source --no-check -x "$dsc" "$out/download/$source-src" >/dev/null || return 1
  [ -f "$out/download/$source-src/$check" ] || return 1
  mv "$out/download/$source-src" "$out/src"
  rm -rf "$out/download"
  echo "fetch_debian_source: $source $version in $out/src (from $cache)"
}
if [ -f "$cache/complete" ] && unpack_cached; then exit 0; fi

# deb-src twins of the machine's Debian entries: one-line sources.list files and deb822 .sources.
list="$work/etc/sources.list"
: > "$list"
shopt -s nullglob
for f in /etc/apt/sources.list /etc/apt/sources.list.d/*.list; do
  [ -f "$f" ] || continue
  sed -nE 's/^[[:space:]]*deb[[:space:]]+(.*debian.*)$/deb-src \1/p' "$f" >> "$list"
done
for f in /etc/apt/sources.list.d/*.sources; do
  awk -v RS= '/debian/ && /Types:[^\n]*deb/ {
      sub(/Types:[^\n]*/, "Types: deb-src"); print; print "" }' "$f" >> "$work/etc/sources.list.d/deb-src.sources"
done
if ! [ -s "$list" ] && ! [ -s "$work/etc/sources.list.d/deb-src.sources" ]; then
  echo "fetch_debian_source: no Debian archive found in /etc/apt/sources.list{,.d}" >&2
  exit 1
fi

apt_opts=(
  -o "Dir::Etc::SourceList=$list" -o "Dir::Etc::SourceParts=$work/etc/sources.list.d"
  -o "Dir::Etc::Preferences=$work/etc/preferences" -o "Dir::Etc::PreferencesParts=$work/etc/preferences.d"
  -o "Dir::State=$work/state" -o "Dir::Cache=$work/cache" -o Debug::NoLocking=1
  -o APT::Sandbox::User="$(id -un)" -q
)
apt-get "${apt_opts[@]}" update >/dev/null
rm -rf "$cache"
# No writable cache (a read-only home): the build tree keeps it instead.
mkdir -p "$cache" 2>/dev/null || { cache="$out/package"; rm -rf "$cache"; mkdir -p "$cache"; }
(cd "$cache" && apt-get "${apt_opts[@]}" source --download-only "$source=$version" >/dev/null)
touch "$cache/complete"
if ! unpack_cached; then
  echo "fetch_debian_source: apt-get source $source=$version gave no $check" >&2
  rm -rf "$cache"
  exit 1
fi
