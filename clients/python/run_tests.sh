#!/usr/bin/env bash
# CTest entry of the Python client's tests: pytest in the venv scripts/install-deps.sh made,
# against the built glint. pytest's exit codes: 0 pass; anything else (1 failures, 2 interrupted,
# 3 internal error, 4 usage, 5 nothing collected) fails this test.
set -u
glint=$1; src=$2
venv="$src/.venv-client"
if [ ! -x "$venv/bin/python" ]; then
  echo "FAIL: $venv is missing: run bash scripts/install-deps.sh (it creates the client test venv)"
  exit 1
fi
export GLINT_BIN="$glint" GLINT_SRC="$src" PYTHONPATH="$src/clients/python${PYTHONPATH:+:$PYTHONPATH}"
export PYTHONDONTWRITEBYTECODE=1
"$venv/bin/python" -m pytest -q -p no:cacheprovider "$src/clients/python/tests" "${@:3}"
rc=$?
case $rc in
  0) exit 0 ;;
  5) echo "FAIL: pytest collected no tests"; exit 1 ;;
  *) echo "FAIL: pytest exited $rc"; exit 1 ;;
esac
