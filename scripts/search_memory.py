#!/usr/bin/env python3
"""Peak resident memory of `hvg scen` per method on a generated 6000 x 6000 map.

Generates random6000-40-0 (`hvg gen --size 6000 --density 40 --seed 0`) and a scenario of far
queries (a start cell in the leftmost eighth, a goal cell in the rightmost eighth, both free,
from a fixed seed; the scenario's length column is the octile distance, a lower bound), then runs
`/usr/bin/time -v hvg scen --map M --scen S --planner P --post Q --threads 1` once per method
and binary. With several binaries the runs alternate (method by method, binary by binary, for
--rounds rounds), so old and new meet the same machine load. Prints one CSV row per run.

  python3 scripts/search_memory.py --hvg build/bin/hvg [--hvg OTHER/hvg ...] [--work DIR]
      [--size 6000] [--queries 10] [--rounds 1] [--methods astar+hvg,jps+hvg,...]
"""
import argparse
import math
import os
import random
import re
import subprocess
import sys

METHODS = ["astar+hvg", "jps+hvg", "jps+hvgplus", "anya+none"]


def write_scenario(map_file, scen_file, count, seed):
    with open(map_file) as f:
        lines = f.read().split("\n")
    height = int(lines[1].split()[1])
    width = int(lines[2].split()[1])
    rows = lines[4:4 + height]
    strip = max(1, width // 8)
    rng = random.Random(seed)

    def draw(x0):
        while True:
            x = x0 + rng.randrange(strip)
            y = rng.randrange(height)
            if rows[y][x] in ".GS":
                return x, y

    name = os.path.basename(map_file)
    with open(scen_file, "w") as out:
        out.write("version 1\n")
        for _ in range(count):
            sx, sy = draw(0)
            gx, gy = draw(width - strip)
            dx, dy = abs(gx - sx), abs(gy - sy)
            octile = max(dx, dy) - min(dx, dy) + min(dx, dy) * math.sqrt(2)
            out.write(f"0\t{name}\t{width}\t{height}\t{sx}\t{sy}\t{gx}\t{gy}\t{octile:.8f}\n")


def run(binary, map_file, scen_file, method):
    planner, post = method.split("+")
    cmd = ["/usr/bin/time", "-v", binary, "scen", "--map", map_file, "--scen", scen_file,
           "--planner", planner, "--post", post, "--threads", "1"]
    p = subprocess.run(cmd, capture_output=True, text=True)
    if p.returncode != 0:
        sys.exit(f"search_memory: {' '.join(cmd)} failed:\n{p.stdout}{p.stderr}")
    rss = int(re.search(r"Maximum resident set size \(kbytes\): (\d+)", p.stderr).group(1))
    cpu = sum(float(re.search(rf"{k} time \(seconds\): ([\d.]+)", p.stderr).group(1))
              for k in ("User", "System"))
    found = re.search(r"found\s+(\d+)", p.stdout).group(1)
    final = re.search(r"final ([\d.]+)", p.stdout)
    return rss, cpu, found, final.group(1) if final else ""


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--hvg", action="append", required=True, help="an hvg binary (repeatable)")
    ap.add_argument("--work", default="/tmp/hvg-search-memory", help="where the map goes")
    ap.add_argument("--size", type=int, default=6000)
    ap.add_argument("--queries", type=int, default=10)
    ap.add_argument("--rounds", type=int, default=1)
    ap.add_argument("--methods", default=",".join(METHODS))
    a = ap.parse_args()

    os.makedirs(a.work, exist_ok=True)
    map_file = os.path.join(a.work, f"random{a.size}-40-0.map")
    scen_file = os.path.join(a.work, f"random{a.size}-40-0-far{a.queries}.scen")
    if not os.path.exists(map_file):
        subprocess.run([a.hvg[0], "gen", "--size", str(a.size), "--density", "40", "--seed", "0",
                        "--out", map_file], check=True, capture_output=True)
    write_scenario(map_file, scen_file, a.queries, 20211)

    print("round,method,binary,max_rss_mib,cpu_s,found,final_length_sum")
    for r in range(a.rounds):
        for method in a.methods.split(","):
            for binary in a.hvg:
                rss, cpu, found, final = run(binary, map_file, scen_file, method)
                print(f"{r},{method},{binary},{rss / 1024:.1f},{cpu:.2f},{found},{final}",
                      flush=True)


if __name__ == "__main__":
    main()
