#!/usr/bin/env bash
# Builds the Debian package agrimap_<version>_amd64.deb with CPack (DEB generator,
# cmake/Packaging.cmake) from the build tree in build/, and prints its path.
#
# Usage: scripts/package.sh [--no-build] [--out DIR]
#   --no-build  package build/ as it is (the package test does this: it reuses the tree
#               ctest runs in and rebuilds nothing)
#   --out DIR   where the .deb goes (default build/); CPack's staging tree goes there too
#
# The package installs to /usr: bin/agrimap and bin/agrimap-cli, the private core libraries
# and the plugins in lib/agrimap/ (RUNPATH $ORIGIN-relative), share/agrimap/translations and
# share/agrimap/demo, the desktop entry, icons (SVG and PNG from rsvg-convert), the MIME type
# of *.agrimap.json, man pages and bash completion. Depends comes from dpkg-shlibdeps.
#
# Man pages: pandoc turns Markdown into man(7). agrimap-cli(1) is packaging/agrimap-cli.1.md
# (NAME, SYNOPSIS) followed by docs/cli.md itself, so the page is the full reference (every
# flag, JSON key and exit code) and cannot drift from it; help2man would only repeat the
# one-line --help summaries. agrimap(1) is docs/agrimap.1.md, the workbench's options as
# `agrimap --help` lists them.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="$root/build"
out="$build"
do_build=1
while [ $# -gt 0 ]; do
  case "$1" in
    --no-build) do_build=0 ;;
    --out)
      [ $# -ge 2 ] || { echo "package: error: --out needs a folder" >&2; exit 2; }
      out="$2"
      shift
      ;;
    *) echo "package: error: unknown argument '$1' (use --no-build, --out DIR)" >&2; exit 2 ;;
  esac
  shift
done

if [ "$do_build" -eq 1 ]; then
  bash "$root/scripts/build.sh" -DAGRIMAP_WERROR=ON
fi
[ -f "$build/CPackConfig.cmake" ] || {
  echo "package: error: no $build/CPackConfig.cmake: build first (scripts/build.sh)" >&2
  exit 2
}
for tool in cpack dpkg-deb dpkg-shlibdeps pandoc rsvg-convert; do
  command -v "$tool" >/dev/null || {
    echo "package: error: $tool not found (scripts/install-deps.sh installs it)" >&2
    exit 2
  }
done
for f in packaging/man/agrimap.1.gz packaging/man/agrimap-cli.1.gz \
  packaging/icons/48x48/apps/agrimap.png; do
  [ -f "$build/$f" ] || {
    echo "package: error: $build/$f is missing: reconfigure and build (pandoc and" \
      "rsvg-convert were not found when build/ was configured)" >&2
    exit 2
  }
done

mkdir -p "$out"
out="$(cd "$out" && pwd)"
version="$(sed -n 's/^set(CPACK_PACKAGE_VERSION "\(.*\)")$/\1/p' "$build/CPackConfig.cmake")"
deb="$out/agrimap_${version}_amd64.deb"
rm -f "$deb"
(cd "$build" && cpack --config CPackConfig.cmake -B "$out" >"$out/cpack.log" 2>&1) || {
  echo "package: error: cpack failed; its log:" >&2
  tail -40 "$out/cpack.log" >&2
  exit 1
}
[ -f "$deb" ] || { echo "package: error: cpack wrote no $deb (see $out/cpack.log)" >&2; exit 1; }
echo "$deb"
