#!/usr/bin/env bash
# A build step of the web target only: Dear ImGui's sources, which libimgui-dev does not ship
# (headers and an x86 libimgui.a), from Debian's source package of the same version as the
# installed libimgui-dev, through apt-get source. The user's apt configuration is left alone:
# the deb-src entries (the same Debian archives the machine's own apt sources name), apt's state
# and its cache all live in a private folder inside the build tree.
#   fetch_imgui_source.sh OUT_DIR   ->  OUT_DIR/imgui/{imgui.cpp,...,backends/}
set -euo pipefail
out="$1"
work="$out/apt"
mkdir -p "$work/etc/sources.list.d" "$work/etc/preferences.d" "$work/state/lists/partial" \
         "$work/cache/archives/partial"

version="$(dpkg-query -W -f='${source:Version}' libimgui-dev 2>/dev/null || true)"
if [ -z "$version" ]; then
  echo "fetch_imgui_source: libimgui-dev is not installed (run ./.ci/deps.sh)" >&2
  exit 1
fi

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
  echo "fetch_imgui_source: no Debian archive found in /etc/apt/sources.list{,.d}" >&2
  exit 1
fi

apt_opts=(
  -o "Dir::Etc::SourceList=$list" -o "Dir::Etc::SourceParts=$work/etc/sources.list.d"
  -o "Dir::Etc::Preferences=$work/etc/preferences" -o "Dir::Etc::PreferencesParts=$work/etc/preferences.d"
  -o "Dir::State=$work/state" -o "Dir::Cache=$work/cache" -o Debug::NoLocking=1
  -o APT::Sandbox::User="$(id -un)" -q
)
apt-get "${apt_opts[@]}" update >/dev/null
rm -rf "$out/src"
mkdir -p "$out/src"
(cd "$out/src" && apt-get "${apt_opts[@]}" source "imgui=$version" >/dev/null)
dir="$(find "$out/src" -mindepth 1 -maxdepth 1 -type d -name 'imgui-*' | head -n 1)"
if [ -z "$dir" ] || ! [ -f "$dir/imgui.cpp" ] || ! [ -f "$dir/backends/imgui_impl_opengl3.cpp" ]; then
  echo "fetch_imgui_source: apt-get source imgui=$version gave no imgui.cpp" >&2
  exit 1
fi
rm -rf "$out/imgui"
mv "$dir" "$out/imgui"
echo "fetch_imgui_source: Dear ImGui $version in $out/imgui"
