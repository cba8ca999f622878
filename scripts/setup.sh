#!/usr/bin/env bash
# Installs what ece needs from Debian 12 packages, and only what is missing.
#   bash scripts/setup.sh           # build + test dependencies
#   bash scripts/setup.sh --peers   # also FCL, OMPL, Bullet (benches and cross-check tests) and
#                                   # ompl-demos (its ompl_benchmark_statistics reads our OMPL logs)
# Works as root on a fresh machine (uses sudo when not root and sudo exists).
set -euo pipefail

packages=(build-essential cmake git libeigen3-dev libnanoflann-dev catch2 libcli11-dev nlohmann-json3-dev liburdfdom-dev)
if [[ "${1:-}" == "--peers" ]]; then
  packages+=(libfcl-dev libompl-dev libbullet-dev ompl-demos python3)
fi

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if ((${#missing[@]} == 0)); then
  echo "setup: all ${#packages[@]} packages present"
  exit 0
fi

echo "setup: installing ${missing[*]}"
SUDO=""
if [[ $(id -u) -ne 0 ]]; then
  command -v sudo >/dev/null && SUDO="sudo" || { echo "setup: need root or sudo" >&2; exit 1; }
fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
