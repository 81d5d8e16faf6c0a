#!/usr/bin/env bash
# Installs every build and test dependency of Glint from Debian 12 packages (and a Python
# virtual environment from PyPI for the reference-fixture scripts). Idempotent: when all is
# present it only checks and returns within a second or two.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)

APT_PACKAGES=(
  build-essential cmake ninja-build pkg-config git
  clang libclang-rt-14-dev    # libFuzzer targets (runtime libraries)
  libembree-dev libtbb-dev
  libopencv-dev libeigen3-dev libassimp-dev
  libopenexr-dev libpng-dev   # images are written through these, not OpenCV imgcodecs
  libcpprest-dev libssl-dev
  catch2
  libosmesa6-dev
  liberfa-dev
  libboost-dev libboost-math-dev
  nlohmann-json3-dev libcli11-dev libsqlite3-dev
  libfftw3-dev                # FFT power spectra (server/analysis)
  python3-venv
)

missing=()
for p in "${APT_PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "install-deps: installing ${missing[*]}"
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO=sudo
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
else
  echo "install-deps: Debian packages present"
fi

# A project-local venv made from a requirements file, rebuilt only when the file changes (the
# stamp is a copy of it).
ensure_venv() {  # dir requirements label
  local dir=$1 req=$2 label=$3
  if [ ! -x "$dir/bin/python" ] || ! cmp -s "$req" "$dir/.req-stamp"; then
    echo "install-deps: preparing $label in $(basename "$dir")"
    python3 -m venv "$dir"
    "$dir/bin/pip" install -q --disable-pip-version-check -r "$req"
    cp "$req" "$dir/.req-stamp"
  else
    echo "install-deps: $label present"
  fi
}

# The Python client's test environment (clients/python/run_tests.sh, run by CTest).
ensure_venv "$here/.venv-client" "$here/clients/python/requirements-test.txt" "the client test venv"

# Python tools that regenerate reference fixtures (tests read the committed fixtures and do
# not need them): only with --reference.
if [ "${1:-}" = "--reference" ]; then
  ensure_venv "$here/.venv" "$here/scripts/requirements-ref.txt" "the reference venv"
fi
