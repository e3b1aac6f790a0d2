#!/usr/bin/env bash
# Installs Manimo's build and test dependencies from Debian packages.
# Idempotent: does nothing (and prints nothing) when everything is present.
set -euo pipefail
packages=(
  cmake g++ make pkg-config ccache clang-format python3
  libglfw3-dev libimgui-dev libglm-dev libeigen3-dev python3-glad doctest-dev
  libspectra-dev libnanoflann-dev libxtensor-dev libcli11-dev nlohmann-json3-dev libstb-dev
  libbenchmark-dev libassimp-dev libtinygltf-dev libnlopt-dev
  blender
  clang libclang-rt-14-dev llvm-14
  xvfb xauth xdotool libgl1-mesa-dri
  python3-numpy python3-sklearn
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0
echo "install-deps: installing ${missing[*]}" >&2
sudo=""
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null || {
    echo "install-deps: run as root, or install sudo, to install: ${missing[*]}" >&2; exit 1; }
  sudo="sudo"
fi
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
