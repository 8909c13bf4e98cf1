#!/usr/bin/env bash
# Install bevelrig's build and test dependencies from Debian 12's packages (run as root).
set -euo pipefail
export DEBIAN_FRONTEND=noninteractive
PKGS=(build-essential cmake pkg-config libode-dev libccd-dev libfcl-dev libosmesa6-dev libpng-dev
      libcjson-dev libinih-dev libcairo2-dev fonts-dejavu-core libkissfft-dev libarchive-dev
      clang libclang-rt-14-dev valgrind)
missing=()
for p in "${PKGS[@]}"; do dpkg -s "$p" >/dev/null 2>&1 || missing+=("$p"); done
if [ ${#missing[@]} -gt 0 ]; then
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi
