#!/usr/bin/env bash
# Installs the Debian 12 packages tbeam needs (as root), skipping those present.
set -euo pipefail
pkgs=(build-essential cmake pkg-config
      libeigen3-dev libsundials-dev libsuitesparse-dev
      libgtest-dev libgmock-dev libbenchmark-dev
      libcli11-dev libtoml11-dev nlohmann-json3-dev libfmt-dev
      python3 python3-dev python3-numpy python3-matplotlib python3-pytest pybind11-dev python3-pybind11 python3-dolfinx
      clang libfuzzer-14-dev clang-format git
      parallel slurm-wlm munge calculix-ccx)
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "tbeam: installing ${missing[*]}"
  if [ "$(id -u)" -ne 0 ]; then SUDO=sudo; else SUDO=; fi
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi
