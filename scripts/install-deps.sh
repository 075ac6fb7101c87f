#!/usr/bin/env bash
# Installs the Debian packages slope-sph needs. Idempotent: when every package is already
# installed it only checks (a fraction of a second) and touches nothing.
#   scripts/install-deps.sh          everything (SPH, FEM reference, tests, benchmarks, reports)
#   scripts/install-deps.sh --no-fem everything but deal.II
set -euo pipefail

packages=(
  build-essential cmake pkg-config
  libeigen3-dev libgtest-dev libgmock-dev libbenchmark-dev libhdf5-dev
  libtomlplusplus-dev nlohmann-json3-dev libcli11-dev libnanoflann-dev
  valgrind openmpi-bin libopenmpi-dev clang libclang-rt-14-dev
  python3-matplotlib python3-h5py python3-numpy chromium
)
if [ "${1:-}" != "--no-fem" ]; then
  packages+=(libdeal.ii-dev)
fi

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
[ ${#missing[@]} -eq 0 ] && exit 0

echo "install-deps: installing ${missing[*]}"
sudo_cmd=()
[ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
echo "install-deps: done"
