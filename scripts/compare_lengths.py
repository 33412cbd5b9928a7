#!/usr/bin/env python3
"""Compare every query's final length between two builds of the CLI (docs/testing.md, "Lengths
against a reference build").

For each map, runs `BIN scen --map M --scen M.scen --planner P --post POST --threads 1 --csv F`
with the reference binary and with the new one, joins the two CSVs by query index and counts the
queries whose final length is equal (to the 17 digits the CSV prints), shorter or longer in the
new build. The new CLI validates every final path (validatePath; exit status 3 otherwise), so a
shorter length is a valid path. Exit status 1 if any query is longer, has a different grid path
length (the input changed: the comparison would mean nothing), or is missing.

    scripts/compare_lengths.py --old /path/to/reference/hvg --new build/bin/hvg \\
        --planner jps ../shared/maps/street/512/*.map

The reference's CSVs are kept in --cache (default /tmp/hvg-compare-cache) and reused when the
same binary (by size and modification time), map, planner and post-processor come again.
"""
import argparse
import csv
import hashlib
import os
import pathlib
import subprocess
import sys
import tempfile


def run_scen(binary, map_file, planner, post, out_csv):
    cmd = [binary, "scen", "--map", map_file, "--scen", map_file + ".scen", "--planner", planner,
           "--post", post, "--threads", "1", "--csv", out_csv]
    done = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    if done.returncode != 0:
        sys.exit(f"{' '.join(cmd)}: exit status {done.returncode}\n{done.stderr}")


def read_rows(path):
    with open(path, newline="") as f:
        return {int(r["index"]): r for r in csv.DictReader(f)}


def cached_reference(binary, map_file, planner, post, cache):
    st = os.stat(binary)
    key = f"{os.path.realpath(binary)}:{st.st_size}:{st.st_mtime_ns}:{os.path.realpath(map_file)}"
    key += f":{planner}:{post}"
    name = hashlib.sha1(key.encode()).hexdigest()[:16] + ".csv"
    path = pathlib.Path(cache) / name
    if not path.exists():
        path.parent.mkdir(parents=True, exist_ok=True)
        tmp = str(path) + ".part"
        run_scen(binary, map_file, planner, post, tmp)
        os.replace(tmp, path)
    return str(path)


def compare(old_rows, new_rows):
    counts = {"equal": 0, "shorter": 0, "longer": 0, "input_differs": 0, "missing": 0,
              "no_path": 0}
    worst = []  # (relative change, index) of the longer queries
    gain = 0.0
    for i, o in old_rows.items():
        n = new_rows.get(i)
        if n is None:
            counts["missing"] += 1
            continue
        if o["grid_length"] != n["grid_length"]:
            counts["input_differs"] += 1
            continue
        if not o["final_length"]:
            counts["no_path"] += 1
            continue
        a, b = float(o["final_length"]), float(n["final_length"])
        if o["final_length"] == n["final_length"] or a == b:
            counts["equal"] += 1
        elif b < a:
            counts["shorter"] += 1
            gain += a - b
        else:
            counts["longer"] += 1
            worst.append(((b - a) / a, i))
    return counts, gain, sorted(worst, reverse=True)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--old", required=True, help="reference hvg binary")
    ap.add_argument("--new", required=True, help="hvg binary under test")
    ap.add_argument("--planner", default="jps")
    ap.add_argument("--post", default="hvg")
    ap.add_argument("--cache", default=os.path.join(tempfile.gettempdir(), "hvg-compare-cache"))
    ap.add_argument("maps", nargs="+", help="MovingAI .map files (each with its .map.scen)")
    a = ap.parse_args()
    total = {}
    bad = False
    print(f"{'map':<24} {'queries':>7} {'equal':>7} {'shorter':>7} {'longer':>6} "
          f"{'input!=':>7} {'missing':>7}  shortened by")
    with tempfile.TemporaryDirectory() as tmp:
        for m in a.maps:
            old_csv = cached_reference(a.old, m, a.planner, a.post, a.cache)
            new_csv = os.path.join(tmp, "new.csv")
            run_scen(a.new, m, a.planner, a.post, new_csv)
            counts, gain, worst = compare(read_rows(old_csv), read_rows(new_csv))
            for k, v in counts.items():
                total[k] = total.get(k, 0) + v
            queries = sum(counts.values())
            print(f"{pathlib.Path(m).stem:<24} {queries:>7} {counts['equal']:>7} "
                  f"{counts['shorter']:>7} {counts['longer']:>6} {counts['input_differs']:>7} "
                  f"{counts['missing']:>7}  {gain:.6g}", flush=True)
            for rel, i in worst[:5]:
                print(f"  longer: query {i} by {rel:.3e} (relative)")
            bad |= counts["longer"] > 0 or counts["input_differs"] > 0 or counts["missing"] > 0
    print(f"{'all':<24} {sum(total.values()):>7} {total['equal']:>7} {total['shorter']:>7} "
          f"{total['longer']:>6} {total['input_differs']:>7} {total['missing']:>7}")
    sys.exit(1 if bad else 0)


if __name__ == "__main__":
    main()
