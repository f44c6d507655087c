#!/usr/bin/env bash
# The Debian package as a user gets it: builds it from the built tree (scripts/package.sh
# --no-build, nothing is recompiled), unpacks it with dpkg -x into a scratch root and runs the
# unpacked programs from there with LD_LIBRARY_PATH unset, so only their RUNPATHs find the
# libraries: agrimap-cli --version, plugins --json (every plugin from the scratch root, none
# from the working directory), the demo project headless through `check` with its thresholds,
# the workbench under Xvfb photographed (the PNG must not be blank, the German translation
# must load), the bash completion, then lintian with no errors and no warnings but the
# accepted ones below.
# Usage: package_test.sh BUILD_DIR SOURCE_DIR. Exit 77 (ctest: skipped) when a tool is missing.
set -uo pipefail
build="$(cd "$1" && pwd)"
src="$(cd "$2" && pwd)"
for tool in dpkg-deb lintian xvfb-run readelf identify pandoc rsvg-convert; do
  if ! command -v "$tool" >/dev/null; then
    echo "SKIPPED: $tool is not installed (scripts/install-deps.sh installs it)"
    exit 77
  fi
done

# Accepted lintian warnings, each with its reason (any other warning or error fails):
accepted=(
  # CPack's DEB generator adds `ldconfig` to postinst/postrm whenever a shared library lies
  # in a folder whose parent is /usr/lib, which includes the private /usr/lib/agrimap; the
  # call is harmless (ldconfig does not look there) and CPack has no switch to drop it.
  maintscript-calls-ldconfig
)
scratch="$(mktemp -d "${TMPDIR:-/tmp}/agrimap-package-test.XXXXXX")"
trap 'rm -rf "$scratch"' EXIT
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }

start=$SECONDS
deb="$(bash "$src/scripts/package.sh" --no-build --out "$scratch/pkg")" || {
  echo "FAIL: scripts/package.sh failed"
  exit 1
}
echo "package: $(basename "$deb"), $(du -m "$deb" | cut -f1) MB, built in $((SECONDS - start)) s"
version="$(dpkg-deb -f "$deb" Version)"
[ "$(basename "$deb")" = "agrimap_${version}_amd64.deb" ] || fail "file name $(basename "$deb")"
depends="$(dpkg-deb -f "$deb" Depends)"
echo "Depends: $depends"
grep -q 'libqt6widgets6' <<<"$depends" || fail "Depends lacks libqt6widgets6 (dpkg-shlibdeps)"
grep -Eq -- '-dev( |,|$)' <<<"$depends" && fail "Depends names a -dev package"

root="$scratch/root"
dpkg-deb -x "$deb" "$root" || { echo "FAIL: dpkg-deb -x"; exit 1; }
for f in usr/bin/agrimap usr/bin/agrimap-cli usr/lib/agrimap/libagrimap_pipeline.so \
  usr/lib/agrimap/plugins/afpcp_slam.so usr/lib/agrimap/plugins/agrisim.so \
  usr/share/agrimap/translations/agrimap_de.qm usr/share/agrimap/translations/agrimap_zh_CN.qm \
  usr/share/agrimap/demo/demo.agrimap.json usr/share/agrimap/demo/demo.expect.json \
  usr/share/agrimap/demo/greenhouse.bag usr/share/applications/agrimap.desktop \
  usr/share/mime/packages/agrimap.xml usr/share/icons/hicolor/scalable/apps/agrimap.svg \
  usr/share/icons/hicolor/48x48/apps/agrimap.png usr/share/icons/hicolor/256x256/apps/agrimap.png \
  usr/share/man/man1/agrimap.1.gz usr/share/man/man1/agrimap-cli.1.gz \
  usr/share/bash-completion/completions/agrimap-cli usr/share/doc/agrimap/copyright; do
  [ -s "$root/$f" ] || fail "the package lacks /$f"
done
[ "$(identify -format '%wx%h' "$root/usr/share/icons/hicolor/128x128/apps/agrimap.png")" = \
  128x128 ] || fail "the 128x128 icon is not 128x128"
zcat "$root/usr/share/man/man1/agrimap-cli.1.gz" | grep -q '^\.SS.*eval traj' ||
  fail "agrimap-cli(1) lacks docs/cli.md's 'eval traj' section"

# Every ELF file: a RUNPATH, $ORIGIN-relative, nothing of the build machine.
elves=0
while IFS= read -r -d '' f; do
  head -c 4 "$f" | grep -q 'ELF' || continue
  elves=$((elves + 1))
  runpath="$(readelf -d "$f" | sed -n 's/.*(\(RUNPATH\|RPATH\)).*\[\(.*\)\]/\1 \2/p')"
  case "$runpath" in
    "RUNPATH \$ORIGIN"*) ;;
    *) fail "${f#"$root"}: RUNPATH is '$runpath', not \$ORIGIN-relative" ;;
  esac
  grep -q "$build" <<<"$runpath" && fail "${f#"$root"}: RUNPATH names the build tree"
done < <(find "$root/usr/bin" "$root/usr/lib" -type f -print0)
echo "ELF files: $elves, all with \$ORIGIN RUNPATHs"

# Run from a folder with a decoy plugin folder: it must not be looked at.
work="$scratch/work"
mkdir -p "$work/lib/agrimap/plugins" "$work/bin"
echo "not a plugin" >"$work/lib/agrimap/plugins/decoy.so"
cd "$work" || exit 1
unset LD_LIBRARY_PATH AGRIMAP_PLUGIN_PATH
cli="$root/usr/bin/agrimap-cli"
got="$("$cli" --version 2>&1)"
[ "$got" = "agrimap-cli $version" ] || fail "--version printed '$got', not 'agrimap-cli $version'"
"$cli" plugins --json >"$scratch/plugins.json" 2>"$scratch/plugins.err" ||
  fail "plugins --json: $(cat "$scratch/plugins.err")"
python3 - "$scratch/plugins.json" "$root" <<'PY' || fails=$((fails + 1))
import glob, json, sys
doc, root = json.load(open(sys.argv[1])), sys.argv[2]
want = sorted(glob.glob(root + "/usr/lib/agrimap/plugins/*.so"))
got = sorted(p["path"] for p in doc["plugins"])
problems = []
if doc["plugin_dir"] != root + "/usr/lib/agrimap/plugins":
    problems.append("plugin_dir is " + doc["plugin_dir"])
if got != want:
    problems.append("loaded %s, shipped %s" % (got, want))
if doc["failures"]:
    problems.append("failures: %s" % doc["failures"])
if problems:
    print("FAIL: plugins --json: " + "; ".join(problems))
    sys.exit(1)
print("plugins --json: %d plugins from the scratch root, no failures" % len(got))
PY

# The bash completion, with bash-completion's two helpers stubbed (it may not be installed).
complete_words() {
  bash -c '_init_completion() { words=("${COMP_WORDS[@]}"); cword=$COMP_CWORD
      cur=${words[cword]}; prev=${words[cword - 1]}; }
    _filedir() { COMPREPLY=(FILES); }
    source "$1"; shift; COMP_WORDS=("$@"); COMP_CWORD=$(($# - 1)); _agrimap_cli
    echo "${COMPREPLY[*]}"' sh "$root/usr/share/bash-completion/completions/agrimap-cli" "$@"
}
got="$(complete_words "$cli" ru)"
[ "$got" = "run" ] || fail "completion of 'ru' is '$got', not 'run'"
got="$(complete_words "$cli" eval t)"
[ "$got" = "traj" ] || fail "completion of 'eval t' is '$got', not 'traj'"
got="$(complete_words "$cli" run --pipeline cartographer2d)"
[ "$got" = "cartographer2d cartographer2d_scan" ] ||
  fail "completion of '--pipeline cartographer2d' is '$got'"
got="$(complete_words "$cli" check --ex)"
[ "$got" = "--expect" ] || fail "completion of 'check --ex' is '$got', not '--expect'"
echo "bash completion: subcommand, eval kind, pipeline id and flag cases checked"

demo="$root/usr/share/agrimap/demo"
start=$SECONDS
if "$cli" check "$demo/demo.agrimap.json" --out "$scratch/demo-out" --expect \
  "$demo/demo.expect.json" >"$scratch/check.log" 2>&1; then
  echo "demo headless: check passed in $((SECONDS - start)) s"
else
  fail "the demo project's check failed: $(tail -5 "$scratch/check.log")"
fi
[ -s "$scratch/demo-out/trajectory.tum" ] || fail "the demo run wrote no trajectory.tum"

png="$scratch/workbench.png"
start=$SECONDS
xvfb-run -a -s "-screen 0 1600x1000x24" "$root/usr/bin/agrimap" "$demo/demo.agrimap.json" \
  --run --lang de --screenshot "$png" >"$scratch/gui.log" 2>&1 ||
  fail "the workbench failed: $(tail -5 "$scratch/gui.log")"
grep -q 'no de translation' "$scratch/gui.log" && fail "the workbench found no German .qm"
if [ -s "$png" ]; then
  colours="$(identify -format '%k' "$png")"
  size="$(identify -format '%wx%h' "$png")"
  echo "workbench screenshot: $size, $colours colours, $((SECONDS - start)) s"
  [ "$colours" -gt 256 ] || fail "the screenshot is blank or nearly ($colours colours)"
  mkdir -p "$build/screenshots" && cp "$png" "$build/screenshots/package-workbench.png"
else
  fail "the workbench wrote no screenshot"
fi

start=$SECONDS
suppress=()
[ ${#accepted[@]} -gt 0 ] && suppress=(--suppress-tags "$(IFS=,; echo "${accepted[*]}")")
lintian --tag-display-limit 0 --fail-on error,warning "${suppress[@]}" "$deb" \
  >"$scratch/lintian.log" 2>&1
lintian_status=$?
grep -v 'running with root privileges' "$scratch/lintian.log" | sed 's/^/lintian: /'
[ "$lintian_status" -eq 0 ] || fail "lintian exit status $lintian_status (errors or warnings)"
grep -Eq '^[EW]: ' "$scratch/lintian.log" && fail "lintian reported errors or warnings"
echo "lintian: $((SECONDS - start)) s"

[ "$fails" -eq 0 ] && echo "package test: passed" || echo "package test: $fails failures"
[ "$fails" -eq 0 ]
