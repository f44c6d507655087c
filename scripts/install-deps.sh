#!/usr/bin/env bash
# Installs every build, test and run dependency of agrimap from Debian 12 packages.
# Idempotent: when every package is already installed it only checks and exits (< 1 s).
set -euo pipefail

PACKAGES=(
  # toolchain
  build-essential cmake ninja-build ccache pkg-config clang-format git
  # GUI
  qt6-base-dev libqt6opengl6-dev qt6-tools-dev qt6-tools-dev-tools qt6-l10n-tools
  libgl-dev libglx-dev
  # algorithms
  libvtk9-dev libpcl-dev libeigen3-dev libceres-dev libopencv-dev libgdal-dev gdal-bin
  libboost-graph-dev libboost-program-options-dev libembree-dev libnanoflann-dev
  # FFTW (single precision): phasecorr_slam's DFTs, ~5x faster than cv::dft at 1024^2
  libfftw3-dev
  # TBB: lidar_odometry's own GICP runs its covariances and normal equations in parallel
  libtbb-dev
  # ROS 1 bags and messages
  librosbag-storage-dev libroscpp-core-dev libstd-msgs-dev libsensor-msgs-dev
  libnav-msgs-dev libgeometry-msgs-dev libtf2-msgs-dev python3-rosbag
  # ROS 2 bags and compression
  libsqlite3-dev libzstd-dev liblz4-dev libbz2-dev zlib1g-dev
  # tests
  libgtest-dev libgmock-dev libbenchmark-dev xvfb xauth x11-utils imagemagick
  python3 python3-numpy nlohmann-json3-dev libcli11-dev libxxhash-dev
  # map YAML (Nav2 map_server files)
  libyaml-cpp-dev
  # libFuzzer harnesses of the hand-written parsers (scripts/fuzz.sh, run briefly by CI)
  clang-14 libclang-rt-14-dev
  # a CJK font, so the Simplified Chinese interface shows its characters
  fonts-wqy-microhei
  # GNU time: the benchmarks' peak RSS of a child process (scripts/bench-afpcp.sh)
  time
  # the Debian package (scripts/package.sh): PNG icons from the SVG, man pages from
  # docs/cli.md and docs/agrimap.1.md, the package checker its test runs
  librsvg2-bin pandoc lintian
)

# npm packages of the MCAP cross-check test (tests/mcap_js: @mcap/core,
# @foxglove/rosmsg2-serialization). Node.js 20 comes with the machine (NodeSource), not from
# Debian. `npm ci` runs only when package-lock.json is newer than the installed tree.
mcap_js_deps() {
  local dir
  dir="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)/tests/mcap_js"
  if ! command -v npm >/dev/null 2>&1; then
    echo "install-deps: npm not found; the MCAP JavaScript cross-check test will be skipped"
  elif [ ! -f "$dir/node_modules/.package-lock.json" ] ||
    [ "$dir/package-lock.json" -nt "$dir/node_modules/.package-lock.json" ]; then
    (cd "$dir" && npm ci --no-audit --no-fund --loglevel=error)
  fi
}

# Optional: a single-node Slurm for the `sweep --slurm` test (tests/cli/slurm_sweep_test.sh,
# SKIPPED without it). May fail (offline, no root): the build does not need it.
optional_deps() {
  dpkg-query -W -f='${Status}' slurm-wlm munge 2>/dev/null | grep -c "install ok installed" |
    grep -qx 2 && return 0
  ${SUDO:-} apt-get install -y -qq --no-install-recommends slurm-wlm munge >/dev/null 2>&1 ||
    echo "install-deps: optional slurm-wlm, munge not installed; the Slurm sweep test will skip"
}

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#PACKAGES[@]} packages present"
  [ "$(id -u)" -eq 0 ] && optional_deps
  mcap_js_deps
  exit 0
fi

if [ "$(id -u)" -ne 0 ]; then
  SUDO=sudo
else
  SUDO=
fi
echo "install-deps: installing ${#missing[@]} packages: ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
echo "install-deps: done"
optional_deps
mcap_js_deps
