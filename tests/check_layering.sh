#!/bin/bash
# Layering check (CTest "layering"): the libraries point one way,
# glint_dynamics <- glint_renderer <- glint_server. Fails if a file under dynamics/ includes
# renderer/ or server/, or a file under renderer/ includes server/. It first checks itself on
# a scratch tree with a forbidden include, so it cannot pass by finding nothing.
set -u
root=${1:?usage: check_layering.sh SOURCE_DIR}

violations() {  # $1 = tree root; prints offending lines
  local r=$1
  grep -rnE '^\s*#\s*include\s*[<"](renderer|server)/' "$r/dynamics" --include='*.cpp' --include='*.hpp' --include='*.h' 2>/dev/null
  grep -rnE '^\s*#\s*include\s*[<"]server/' "$r/renderer" --include='*.cpp' --include='*.hpp' --include='*.h' 2>/dev/null
}

scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
mkdir -p "$scratch/dynamics/core" "$scratch/renderer/film"
echo '#include "renderer/scene/scene.hpp"' > "$scratch/dynamics/core/bad.cpp"
echo '#include <server/cli/commands.hpp>' > "$scratch/renderer/film/bad.hpp"
n=$(violations "$scratch" | wc -l)
if [ "$n" -ne 2 ]; then echo "self-check failed: found $n of 2 planted violations"; exit 1; fi

[ -d "$root/dynamics" ] && [ -d "$root/renderer" ] || { echo "no dynamics/ or renderer/ under $root"; exit 1; }
out=$(violations "$root")
if [ -n "$out" ]; then
  echo "layering violations (dynamics must not include renderer/ or server/; renderer must not include server/):"
  echo "$out"
  exit 1
fi
echo "layering ok"
