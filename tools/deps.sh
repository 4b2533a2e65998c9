#!/usr/bin/env bash
# Installs the Debian packages Seedwood builds with, only those missing. Sourced by tools/run and tools/test.
set -euo pipefail
SEEDWOOD_PACKAGES=(cmake g++ make pkg-config libimgui-dev libglfw3-dev libglm-dev libosmesa6-dev nlohmann-json3-dev
  libstb-dev libtinygltf-dev python3-glad libgtest-dev libgmock-dev libbenchmark-dev libcli11-dev xvfb xauth zlib1g-dev
  libmeshoptimizer-dev  # quantized GPU-path vertices (core/mesh/packed_rest_mesh.h)
  clang libclang-rt-14-dev)  # clang + libFuzzer runtime: tools/fuzz
missing=()
for p in "${SEEDWOOD_PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
# npm (the glTF validator's installer) may come with another Node.js build than Debian's, whose own npm
# package then cannot be installed beside it: ask for Debian's only when no npm command exists.
command -v npm >/dev/null || missing+=(npm)
if ((${#missing[@]})); then
  echo "seedwood: installing missing packages: ${missing[*]}"
  SUDO=""
  [ "$(id -u)" -eq 0 ] || SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
