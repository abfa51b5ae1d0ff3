#!/usr/bin/env bash
# Installs what spacecurve needs to build and test, from Debian 12's archive.
set -euo pipefail
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
PACKAGES=(
  cmake make g++ ccache pkg-config
  libpcl-dev libeigen3-dev libnanoflann-dev libcgal-dev
  libcli11-dev nlohmann-json3-dev libfmt-dev
  libgtest-dev
  clang-14 libclang-rt-14-dev libomp-14-dev util-linux
)
missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "spacecurve: installing ${missing[*]}"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi
