#!/usr/bin/env bash
# Installs the Debian 12 packages Planar Sections needs, only those missing.
# Used by `make demo`, `make test` and CI. Needs root (or sudo) when something is missing.
set -euo pipefail
PKGS=(
  build-essential cmake ccache pkg-config
  libcgal-dev libeigen3-dev libgmp-dev libmpfr-dev libboost-dev
  pybind11-dev python3-dev python3-numpy python3-pytest
  libgtest-dev libgmock-dev
  blender xvfb xauth
  libpolyclipping-dev python3-ezdxf librsvg2-bin
  libnest2d-dev libnlopt-cxx-dev
)
missing=()
for p in "${PKGS[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi
echo "install-deps: installing ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -q
$SUDO apt-get install -y -q "${missing[@]}"
