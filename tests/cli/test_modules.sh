#!/usr/bin/env bash
# The raster engine and the HTTP service are modules the glint binary loads from its own folder
# on demand (docs/architecture.md, "Modules"): the binary does not name their libraries, the
# modules work when present, and a binary without them fails cleanly (exit 3, the code named),
# while every other command still runs.
set -u
GLINT="$1"
SRC="$2"
export GLINT_ASSETS="$SRC/assets"
fail=0
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
check() { if ! eval "$2"; then echo "FAIL: $1"; fail=1; else echo "ok: $1"; fi; }
BIN_DIR=$(dirname "$GLINT")

libs=$(LD_TRACE_LOADED_OBJECTS=1 "$GLINT")
for lib in libOSMesa libLLVM libcpprest libssl libcrypto libsqlite3 libopencv; do
  check "glint does not load $lib at start-up" "! grep -q '$lib' <<<\"\$libs\""
done
check "modules built beside glint" "[ -f '$BIN_DIR/glint_raster.so' ] && [ -f '$BIN_DIR/glint_service.so' ] && [ -f '$BIN_DIR/glint_plots.so' ]"
check "the raster module names OSMesa" "ldd '$BIN_DIR/glint_raster.so' | grep -q libOSMesa"
check "the plots module names OpenCV" "ldd '$BIN_DIR/glint_plots.so' | grep -q libopencv_imgproc"

# A light curve to plot: 10 min of a 7 min sinusoid at 10 s.
awk 'BEGIN { print "t_s,mag_V,mag_V_sigma,flags"; for (i = 0; i <= 60; ++i) printf "%d,%.6f,0.01,\n", 10 * i, 12 + sin(2 * 3.14159265 * 10 * i / 420) }' >"$TMP/curve.csv"
"$GLINT" plot "$TMP/curve.csv" --out "$TMP/curve.png" >/dev/null 2>"$TMP/plot.err"
check "plot through the module exits 0 and writes a PNG" "[ $? -eq 0 ] && [ \"\$(head -c 4 '$TMP/curve.png' | tail -c 3)\" = PNG ]"

view=(render --model builtin:sphere --sun-dir 0,0,1 --obs-dir 0,1,1 --bands V --resolution 16)
"$GLINT" "${view[@]}" --engine raster >"$TMP/raster.json" 2>"$TMP/raster.err"
check "raster render through the module exits 0" "[ $? -eq 0 ] && grep -q '\"engine\": \"raster\"' '$TMP/raster.json'"

# The same binary alone in a folder: no modules beside it (the current folder is not searched).
mkdir "$TMP/alone"
cp "$GLINT" "$TMP/alone/glint"
cd "$BIN_DIR"  # even from the folder that has the modules
"$TMP/alone/glint" --version >/dev/null
check "--version without modules exits 0" "[ $? -eq 0 ]"
"$TMP/alone/glint" "${view[@]}" --spp 2 >/dev/null 2>"$TMP/pt.err"
check "path-traced render without modules exits 0" "[ $? -eq 0 ]"
"$TMP/alone/glint" "${view[@]}" --engine raster >/dev/null 2>"$TMP/noraster.err"
rc=$?
check "raster render without its module exits 3 (got $rc)" "[ $rc -eq 3 ]"
check "... naming code opengl and the module file" "grep -q 'computation failed (opengl)' '$TMP/noraster.err' && grep -q 'glint_raster.so' '$TMP/noraster.err'"
"$TMP/alone/glint" "${view[@]}" --view shaded --out "$TMP/v.png" >/dev/null 2>"$TMP/noview.err"
rc=$?
check "debug view without the raster module exits 3 (got $rc)" "[ $rc -eq 3 ] && grep -q '(opengl)' '$TMP/noview.err'"
"$TMP/alone/glint" serve --port 1 --data-dir "$TMP/data" >/dev/null 2>"$TMP/noserve.err"
rc=$?
check "serve without its module exits 3 (got $rc)" "[ $rc -eq 3 ] && grep -q 'computation failed (io_error)' '$TMP/noserve.err' && grep -q 'glint_service.so' '$TMP/noserve.err'"

"$TMP/alone/glint" plot "$TMP/curve.csv" --out "$TMP/alone.png" >/dev/null 2>"$TMP/noplot.err"
rc=$?
check "plot without its module exits 3 (got $rc)" "[ $rc -eq 3 ] && grep -q '(io_error)' '$TMP/noplot.err' && grep -q 'glint_plots.so' '$TMP/noplot.err' && [ ! -e '$TMP/alone.png' ]"
"$TMP/alone/glint" analyze "$TMP/curve.csv" --no-plots >/dev/null 2>"$TMP/analyze.err"
check "analyze --no-plots without the plots module exits 0" "[ $? -eq 0 ]"

# A module file that is not a shared object: a clear error, never a crash.
echo "not an ELF file" >"$TMP/alone/glint_raster.so"
"$TMP/alone/glint" "${view[@]}" --engine raster >/dev/null 2>"$TMP/bad.err"
rc=$?
check "an unloadable raster module exits 3 (got $rc)" "[ $rc -eq 3 ] && grep -q '(opengl)' '$TMP/bad.err'"

[ $fail -eq 0 ] && echo "modules: all passed"
exit $fail
