#!/usr/bin/env bash
# Installs the Debian 12 packages rockdem needs to build, test and plot. Idempotent: packages
# already present are skipped, so a second run costs no network and no time.
set -euo pipefail
packages=(build-essential cmake git pkg-config libeigen3-dev libyaml-cpp-dev libhdf5-dev
  libnlopt-cxx-dev libnlopt-dev libceres-dev libgtest-dev libgmock-dev libbenchmark-dev
  gnuplot-nox clang-format clang libclang-rt-14-dev libomp-dev)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi
echo "install-deps: installing ${missing[*]}"
if [ "$(id -u)" -ne 0 ]; then SUDO=sudo; else SUDO=; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
