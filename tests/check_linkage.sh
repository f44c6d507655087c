#!/usr/bin/env bash
# Fails if any binary or plugin links Qt5, if agrimap-cli links Qt Widgets/Gui, or if
# agrimap-cli needs a display.
set -u
build="$1"
status=0
shopt -s nullglob
targets=("$build"/bin/* "$build"/lib/agrimap/plugins/*.so "$build"/lib/libagrimap_*.so)
[ ${#targets[@]} -gt 0 ] || { echo "no binaries under $build"; exit 1; }
for f in "${targets[@]}"; do
  [ -f "$f" ] && [ -x "$f" -o "${f##*.}" = so ] || continue
  if ldd "$f" 2>/dev/null | grep -q 'libQt5'; then
    echo "FAIL: $f links Qt5:"; ldd "$f" | grep libQt5; status=1
  fi
done
cli="$build/bin/agrimap-cli"
# (VTK's data and I/O libraries arrive through Debian's libpcl_io; none of them opens a display.)
if ldd "$cli" | grep -Eq 'libQt6(Widgets|Gui|OpenGL)|libvtkRenderingOpenGL|libvtkGUISupport'; then
  echo "FAIL: agrimap-cli links GUI libraries:"; ldd "$cli" | grep -E 'libQt|libvtkRendering'; status=1
fi
if ! env -u DISPLAY -u WAYLAND_DISPLAY "$cli" plugins --json >/dev/null; then
  echo "FAIL: agrimap-cli plugins failed without a display"; status=1
fi
[ $status -eq 0 ] && echo "linkage: ${#targets[@]} files checked, no Qt5, CLI headless"
exit $status
