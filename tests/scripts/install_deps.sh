#!/usr/bin/env bash
# Installs the Debian 12 packages Continuum builds, runs and tests with. Idempotent: when everything is
# present it only checks (a fraction of a second). Needs root (or sudo) only when something is missing.
set -euo pipefail

packages=(
  cmake g++ make pkg-config git
  libgtest-dev libgmock-dev libbenchmark-dev clang-format clang-14 libclang-rt-14-dev
  libimgui-dev libglfw3-dev libosmesa6-dev libglm-dev nlohmann-json3-dev python3-glad libstb-dev zlib1g-dev
  xvfb xauth xdotool imagemagick librsvg2-bin
  python3 python3-numpy python3-scipy python3-pil
  fonts-dejavu-core fonts-noto-core
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed'; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

echo "install_deps: installing ${missing[*]}" >&2
sudo=""
if [ "$(id -u)" -ne 0 ]; then sudo="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
# Package lists may be empty on a fresh machine; a failed install is retried once after an update.
if ! $sudo apt-get install -y --no-install-recommends "${missing[@]}"; then
  $sudo apt-get update
  $sudo apt-get install -y --no-install-recommends "${missing[@]}"
fi
