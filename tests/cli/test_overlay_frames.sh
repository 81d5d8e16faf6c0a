#!/usr/bin/env bash
# End-to-end: `glint simulate` with outputs.overlay_every = 2 writes the raster engine's overlay
# view of epochs 0, 2, 4 beside the path-traced frames: valid PNGs (chunk CRCs, inflated size)
# of overlay_resolution px square, listed in manifest.json, identical for 1 and 2 threads, and
# the light curve byte-identical to a run without overlays. Bad values exit 2 naming the field.
set -u
glint=$1; src=$2
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fail=0; n=0
ok() { n=$((n+1)); if ! eval "$1"; then echo "FAIL: $2"; fail=$((fail+1)); fi; }

scenario() {  # scenario OUTPUTS_JSON
  cat <<JSON
{"schema": "glint.scenario/1", "object": {"model": "goes8"},
 "orbit": {"tle": ["1 23051U 94022A   05110.02861301  .00000067  00000-0  00000+0 0  7468",
                   "2 23051   1.7976 101.4671 0002807  89.1462 271.4770  0.98903490 47696"]},
 "observer": {"site": "MRO"},
 "time": {"start_utc": "2005-04-20T05:00:00Z", "duration_s": 40, "cadence_s": 10},
 "attitude": {"model": "torque_free",
              "elements": {"mode": "SAM+", "id_kgm2": 3520, "p_phi_s": 60, "pole": {"alpha_deg": 30, "beta_deg": 60}}},
 "render": {"bands": ["V"], "spp": 4, "resolution": 16}$1}
JSON
}
scenario ', "outputs": {"frames_every": 2, "overlay_every": 2, "overlay_resolution": 96}' > "$tmp/ov.json"
scenario ', "outputs": {"frames_every": 2}' > "$tmp/plain.json"

"$glint" -q simulate "$tmp/ov.json" --out "$tmp/t1" --threads 1 > "$tmp/log" 2>&1
ok '[ $? -eq 0 ]' "simulate with overlays, 1 thread ($(cat "$tmp/log"))"
"$glint" -q simulate "$tmp/ov.json" --out "$tmp/t2" --threads 2 > "$tmp/log" 2>&1
ok '[ $? -eq 0 ]' "simulate with overlays, 2 threads ($(cat "$tmp/log"))"
"$glint" -q simulate "$tmp/plain.json" --out "$tmp/plain" --threads 2 > "$tmp/log" 2>&1
ok '[ $? -eq 0 ]' "simulate without overlays ($(cat "$tmp/log"))"

for k in 0 2 4; do
  f=$(printf "frames/overlay_%06d.png" $k)
  ok '[ -s "$tmp/t1/$f" ]' "$f written"
  ok 'cmp -s "$tmp/t1/$f" "$tmp/t2/$f"' "$f identical for 1 and 2 threads"
  ok '[ -s "$tmp/t1/$(printf "frames/frame_%06d.png" $k)" ]' "path-traced frame $k beside it"
done
ok '[ "$(ls "$tmp/t1/frames" | grep -c "^overlay_")" -eq 3 ]' "overlays of epochs 0, 2, 4 only"
ok '[ -z "$(ls -A "$tmp/t1/frames" | grep -v "^overlay_\|^frame_")" ]' "no temporary files left in frames/"
ok '! cmp -s "$tmp/t1/frames/overlay_000000.png" "$tmp/t1/frames/overlay_000002.png"' "epochs 0 and 2 differ (tumbling, text)"
ok 'cmp -s "$tmp/t1/lightcurve.csv" "$tmp/plain/lightcurve.csv"' "light curve byte-identical to a run without overlays"
ok 'cmp -s "$tmp/t2/lightcurve.csv" "$tmp/plain/lightcurve.csv"' "... for 2 threads too"

# Valid PNGs of 96×96 RGB: signature, every chunk's CRC, IDAT inflating to h × (1 + 3w) bytes,
# a picture (many colours: model, arrows, text), not a blank frame, in R G B order.
png_check() {
  python3 - "$1" <<'PY'
import struct, sys, zlib
data = open(sys.argv[1], "rb").read()
assert data[:8] == b"\x89PNG\r\n\x1a\n", "signature"
pos, idat, ihdr = 8, b"", None
while pos < len(data):
    length, kind = struct.unpack(">I4s", data[pos:pos + 8])
    body = data[pos + 8:pos + 8 + length]
    crc, = struct.unpack(">I", data[pos + 8 + length:pos + 12 + length])
    assert zlib.crc32(kind + body) & 0xffffffff == crc, "crc of " + kind.decode()
    if kind == b"IHDR": ihdr = struct.unpack(">IIBBBBB", body)
    if kind == b"IDAT": idat += body
    pos += 12 + length
    if kind == b"IEND": break
w, h, depth, colour = ihdr[:4]
assert (w, h, depth, colour) == (96, 96, 8, 2), "IHDR %s" % (ihdr,)
raw = zlib.decompress(idat)
assert len(raw) == h * (1 + 3 * w), "inflated size"
# undo the PNG filters to count the colours
stride, prev, px = 3 * w, bytearray(3 * w), {}
for y in range(h):
    f, line = raw[y * (stride + 1)], bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
    for i in range(stride):
        a = line[i - 3] if i >= 3 else 0; b = prev[i]; c = prev[i - 3] if i >= 3 else 0
        if f == 1: line[i] = (line[i] + a) & 255
        elif f == 2: line[i] = (line[i] + b) & 255
        elif f == 3: line[i] = (line[i] + (a + b) // 2) & 255
        elif f == 4:
            p = a + b - c; pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
            line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
    for i in range(0, stride, 3): px[bytes(line[i:i + 3])] = px.get(bytes(line[i:i + 3]), 0) + 1
    prev = line
assert len(px) > 50, "only %d colours" % len(px)
# the commonest colour is the views' background, R G B = 18 22 30 (catches swapped channels)
assert max(px, key=px.get) == bytes([18, 22, 30]), "background %s" % list(max(px, key=px.get))
PY
}
for k in 0 2 4; do
  f=$(printf "%s/t1/frames/overlay_%06d.png" "$tmp" $k)
  ok 'png_check "$f"' "overlay $k is a valid 96x96 RGB PNG with a picture"
done
ok 'python3 -c "import json,sys; f=json.load(open(sys.argv[1]))[\"files\"]; sys.exit(not all(\"frames/overlay_%06d.png\" % k in f for k in (0, 2, 4)))" "$tmp/t1/manifest.json"' "manifest.json names the overlays"

# A rerun without overlays into the same folder supersedes them (the manifest says what is current).
"$glint" -q simulate "$tmp/plain.json" --out "$tmp/t1" > /dev/null 2>&1
ok '[ -z "$(ls "$tmp/t1/frames" | grep "^overlay_")" ]' "a later run without overlays removes the earlier ones"

# Bad values: exit 2, the message names the field, nothing written.
bad() {  # bad OUTPUTS_JSON FIELD
  scenario ", \"outputs\": $1" > "$tmp/bad.json"
  rm -rf "$tmp/bad"
  field=$2
  "$glint" -q simulate "$tmp/bad.json" --out "$tmp/bad" > "$tmp/err" 2>&1; rc=$?
  ok '[ $rc -eq 2 ] && grep -q -- "$field" "$tmp/err" && [ ! -e "$tmp/bad/lightcurve.csv" ]' "outputs $1: exit 2 naming $field (got $rc: $(cat "$tmp/err"))"
}
bad '{"overlay_every": -1}' "/outputs/overlay_every"
bad '{"overlay_every": 1.5}' "/outputs/overlay_every"
bad '{"overlay_every": "2"}' "/outputs/overlay_every"
bad '{"overlay_every": 1, "overlay_resolution": 32}' "/outputs/overlay_resolution"
bad '{"overlay_every": 1, "overlay_resolution": 100000}' "/outputs/overlay_resolution"
bad '{"overlay_evry": 1}' "/outputs/overlay_evry"
echo "overlay frames: $((n-fail)) passed, $fail failed"
[ $fail -eq 0 ]
