#!/usr/bin/env bash
# Install the Debian packages platoonsim needs, only those that are missing.
# Idempotent: a second run installs nothing and only checks.
set -euo pipefail

packages=(
  cmake g++ make ninja-build pkg-config
  libgtest-dev libgmock-dev libbenchmark-dev
  libcli11-dev libtomlplusplus-dev nlohmann-json3-dev libfmt-dev libpugixml-dev zlib1g-dev libmimalloc-dev
  libopenmpi-dev openmpi-bin
  python3-matplotlib python3-numpy python3-pytest pybind11-dev python3-dev
  sumo sumo-tools valgrind
  nodejs chromium
)
# `install_deps.sh fuzz` (make fuzz) also installs clang and libFuzzer
if [ "${1:-}" = "fuzz" ]; then
  packages+=(clang libclang-rt-14-dev libfuzzer-14-dev)
fi

# one dpkg-query for all: "name status" per installed package
installed=$(dpkg-query -W -f='${Package} ${Status}\n' "${packages[@]}" 2>/dev/null | awk '/install ok installed/ {print $1}') || true
missing=()
for p in "${packages[@]}"; do
  grep -qx "$p" <<< "$installed" || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

echo "install_deps: installing ${missing[*]}" >&2
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -q
$SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
