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

# The Python client's test environment (clients/python/run_tests.sh, run by CTest): a small
# venv, rebuilt only when its requirements change (the stamp is a copy of the file).
CLIENT_VENV="$here/.venv-client"
CLIENT_REQ="$here/clients/python/requirements-test.txt"
if [ ! -x "$CLIENT_VENV/bin/python" ] || ! cmp -s "$CLIENT_REQ" "$CLIENT_VENV/.req-stamp"; then
  echo "install-deps: preparing the client test venv in .venv-client"
  python3 -m venv "$CLIENT_VENV"
  "$CLIENT_VENV/bin/pip" install -q --disable-pip-version-check -r "$CLIENT_REQ"
  cp "$CLIENT_REQ" "$CLIENT_VENV/.req-stamp"
else
  echo "install-deps: client test venv present"
fi

# Python tools that regenerate reference fixtures (tests read the committed fixtures and do
# not need them): only with --reference, kept in a project-local venv.
VENV="$here/.venv"
REQ="$here/scripts/requirements-ref.txt"
if [ "${1:-}" = "--reference" ]; then
  stamp="$VENV/.req-stamp"
  if [ ! -x "$VENV/bin/python" ] || ! cmp -s "$REQ" "$stamp"; then
    echo "install-deps: preparing Python venv in .venv"
    python3 -m venv "$VENV"
    "$VENV/bin/pip" install -q --disable-pip-version-check -r "$REQ"
    cp "$REQ" "$stamp"
  else
    echo "install-deps: Python venv present"
  fi
fi
