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
  libboost-graph-dev libboost-program-options-dev libembree-dev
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
)

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#PACKAGES[@]} packages present"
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
