#!/usr/bin/python3
"""scripts/plot_bench.py on the tiny committed fixture (test/bench/fixture/): every figure is a real
PNG with something drawn on it, and the summary holds the numbers this test computes itself from
the fixture's rows. usage: plot_bench_test.py SOURCE_DIR WORK_DIR"""
import csv
import importlib.util
import math
import os
import shutil
import statistics
import subprocess
import sys

try:
    import matplotlib.image
except ImportError:
    sys.exit("FAIL: python3-matplotlib is missing: run scripts/install-deps.sh "
             "(apt-get install python3-matplotlib)")

src, work = sys.argv[1], sys.argv[2]
fixture = os.path.join(src, "test", "bench", "fixture")
script = os.path.join(src, "scripts", "plot_bench.py")
shutil.rmtree(work, ignore_errors=True)
images = os.path.join(work, "images")
summary = os.path.join(work, "summary.md")
subprocess.run([sys.executable, script, "--results", fixture, "--images", images, "--summary", summary],
               check=True)
spec = importlib.util.spec_from_file_location("plot_bench", script)
pb = importlib.util.module_from_spec(spec)
spec.loader.exec_module(pb)
failures = []


def check(cond, what):
    if not cond:
        failures.append(what)


for name in ["runtime_vs_size", "runtime_vs_density", "cost_excess_box", "cost_percent_of_astar",
             "cost_time_tradeoff", "hvg_internals", "memory", "ompl_simplifiers"]:
    path = os.path.join(images, name + ".png")
    if not os.path.exists(path):
        failures.append(f"{name}.png was not written")
        continue
    with open(path, "rb") as f:
        check(f.read(8) == b"\x89PNG\r\n\x1a\n", f"{name}.png is not a PNG")
    img = matplotlib.image.imread(path)
    check(img.shape[0] > 200 and img.shape[1] > 200, f"{name}.png is only {img.shape}")
    check(float(img[..., :3].std()) > 0.01, f"{name}.png is blank")


def rows(name):
    with open(os.path.join(fixture, name)) as f:
        return list(csv.DictReader(l for l in f if not l.startswith("#")))


text = open(summary).read()
size512 = rows("size_512.csv")
# Median A* time at 512, and the table row that holds it.
astar = statistics.median(float(r["cpu_ms"]) for r in size512 if r["method"] == "A*")
check(f"| 512 | 3 |" in text, "the 512 row with its 3 queries is missing")
check(pb.fmt(astar) in text.split("| 512 | 3 |")[1].split("\n")[0], f"median A* at 512 ({astar}) missing")
# The 1000 map: ANYA was capped on query 1, so its median is over query 0 only (300 ms).
line1000 = text.split("| 1000 | 2 |")[1].split("\n")[0] if "| 1000 | 2 |" in text else ""
check(line1000.rstrip(" |").endswith(pb.fmt(300.0)), f"capped ANYA median at 1000 wrong: {line1000}")
# Speed-up of A* + HVG over Theta* on the biggest map, over the queries both solved.
big = rows("size_1000.csv")
per = {}
for r in big:
    if r["cpu_ms"]:
        per.setdefault(r["query"], {})[r["method"]] = float(r["cpu_ms"])
want = statistics.median(v["Theta*"] / v["A* + HVG"] for v in per.values())
check(f"{pb.fmt(want)}x (1000)" in text, f"A* + HVG vs Theta* speed-up {want} missing")
# Mean excess over ANYA of A* + HVG on the street class.
street = rows("cost_Berlin_0_512.csv")
exc = []
for k in ("0", "1"):
    L = {r["method"]: float(r["length"]) for r in street if r["query"] == k}
    exc.append(100 * (L["A* + HVG"] / L["ANYA"] - 1))
check(f"| street | A* + HVG | 2 | {pb.fmt(statistics.mean(exc))} |" in text,
      f"street A* + HVG mean excess {statistics.mean(exc)} missing")
# % of A*'s cost for Theta* on the maze.
maze = {r["method"]: float(r["length"]) for r in rows("cost_maze512-1-0.csv")}
check(pb.fmt(100 * maze["Theta*"] / maze["A*"]) in text, "maze Theta* % of A* missing")
# Memory in MB, and the OMPL class changes (simplifyMax changed both paths' class).
check("| random2000-40-0 | 20 | 100 | 300 |" in text, "memory row (20, 100, 300 MB) missing")
check("| rrtconnect | simplifyMax | 2 | " in text and text.split("| rrtconnect | simplifyMax | 2 | ")[1]
      .split("\n")[0].split(" | ")[2] == "2", "simplifyMax's 2 class changes missing")
# Internals: mean |V_HVG| over the two queries (30, 50) on one thread.
check("| street | 2 | 50 | 60 | 40 |" in text, "internals means (|V_h| 50, |V_v| 60, |V_HVG| 40) missing")
# At 50 % the pairs are short: the mean start-goal distance (5) is reported.
check("| 50 | 1 | 5 |" in text, "density 50 % row with its distance 5 missing")

if failures:
    print("FAIL:\n  " + "\n  ".join(failures))
    print("---- summary ----\n" + text)
    sys.exit(1)
print("plot_bench_test: all checks passed")
