#!/usr/bin/env python3
"""Writes a variant of a survey (or scenario) file: each POINTER=JSON argument sets the value
at that JSON pointer (RFC 6901; missing objects on the way are created), e.g. a cheaper budget,
fewer poles or another bus material for the experiments of docs/surveys.md.
Usage: bench/survey/derive_survey.py SRC.json DST.json /base/render/spp=4 \\
           /variations/0/fibonacci/count=40 '/base/object/materials={"bus": "mli"}'"""
import json, sys

src, dst, sets = sys.argv[1], sys.argv[2], sys.argv[3:]
doc = json.load(open(src))
for s in sets:
    pointer, _, value = s.partition("=")
    if not pointer.startswith("/") or not _:
        sys.exit(f"expected /json/pointer=value, got {s!r}")
    keys = [k.replace("~1", "/").replace("~0", "~") for k in pointer[1:].split("/")]
    node = doc
    for k in keys[:-1]:
        node = node[int(k)] if isinstance(node, list) else node.setdefault(k, {})
    last = keys[-1]
    v = json.loads(value)
    if v is None and isinstance(node, dict):
        node.pop(last, None)  # null removes the key (as a merge patch would)
    elif isinstance(node, list):
        node[int(last)] = v
    else:
        node[last] = v
json.dump(doc, open(dst, "w"), indent=1)
