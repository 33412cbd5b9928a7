#!/usr/bin/env python3
"""Scale MovingAI maps and their scenarios by an integer factor (default 2): every cell becomes a
k x k block, every query's coordinates are multiplied by k (the lattice vertex (x, y) becomes
(k x, k y), the same point of the plane), and the scenario's optimal length is multiplied by k.

Used to measure HVG on 1024 x 1024 street maps built from the 512 ones (docs/algorithm.md,
"Map size"):

    scripts/scale_maps.py ../shared/maps/street/512 /tmp/street1024

Each X_512.map becomes X_512x2.map (and .map.scen) in the output folder. The scaled length is the
old octile length times k, an upper bound of the new octile optimum (the finer lattice can do
slightly better); hvg scen only reports it.
"""
import argparse
import pathlib
import sys


def scale_map(text, k, source):
    lines = text.splitlines()
    header = {}
    i = 0
    while i < len(lines) and lines[i].strip() != "map":
        key, _, value = lines[i].partition(" ")
        header[key] = value.strip()
        i += 1
    if i == len(lines) or "height" not in header or "width" not in header:
        sys.exit(f"{source}: not a MovingAI map (expected type/height/width/map header)")
    height, width = int(header["height"]), int(header["width"])
    rows = lines[i + 1:i + 1 + height]
    if len(rows) != height or any(len(r) != width for r in rows):
        sys.exit(f"{source}: expected {height} rows of {width} cells after 'map'")
    out = [f"type {header.get('type', 'octile')}", f"height {height * k}", f"width {width * k}",
           "map"]
    for r in rows:
        wide = "".join(c * k for c in r)
        out.extend([wide] * k)
    return "\n".join(out) + "\n", width * k, height * k


def scale_scen(text, k, name, width, height, source):
    out = []
    for n, line in enumerate(text.splitlines(), 1):
        if n == 1 and line.startswith("version"):
            out.append(line)
            continue
        if not line.strip():
            continue
        f = line.split("\t")
        if len(f) != 9:
            sys.exit(f"{source}:{n}: expected 9 tab-separated fields, got {len(f)}")
        sx, sy, gx, gy = (int(v) * k for v in f[4:8])
        out.append("\t".join([f[0], name, str(width), str(height), str(sx), str(sy), str(gx),
                              str(gy), f"{float(f[8]) * k:.8f}"]))
    return "\n".join(out) + "\n"


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("src", type=pathlib.Path, help="folder of .map files (with .map.scen)")
    ap.add_argument("dst", type=pathlib.Path, help="output folder (created)")
    ap.add_argument("--factor", type=int, default=2)
    a = ap.parse_args()
    if a.factor < 1:
        sys.exit("--factor must be at least 1")
    a.dst.mkdir(parents=True, exist_ok=True)
    maps = sorted(a.src.glob("*.map"))
    if not maps:
        sys.exit(f"{a.src}: no .map files")
    for m in maps:
        name = f"{m.stem}x{a.factor}.map"
        text, w, h = scale_map(m.read_text(), a.factor, m)
        (a.dst / name).write_text(text)
        scen = m.with_name(m.name + ".scen")
        if scen.exists():
            (a.dst / (name + ".scen")).write_text(
                scale_scen(scen.read_text(), a.factor, name, w, h, scen))
    print(f"wrote {len(maps)} maps scaled x{a.factor} to {a.dst}")


if __name__ == "__main__":
    main()
