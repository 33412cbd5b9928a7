#!/usr/bin/python3
"""scripts/plot_bench.py on the tiny committed fixture (test/bench/fixture/): every figure is a real
PNG with something drawn on it, the summary and the docs' tables (--doc) hold the numbers this test
computes itself from the fixture's rows, --check-doc fails on a table that differs, and the
runtime plots say what their points are (no spread claimed for single queries, no line across a
jump in query length). usage: plot_bench_test.py SOURCE_DIR WORK_DIR"""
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

# The docs' tables (--doc): a page with every table the fixture has, between its markers.
names = ["claims", "size_medians", "size_excess", "density_medians", "cost_excess", "cost_max_excess",
         "cost_times", "internals", "memory", "ompl", "ompl_invalid"]
doc = os.path.join(work, "page.md")
page = "# page\n\n<!-- plot_bench results: old -->\n\n" + "".join(
    f"Prose before {n}.\n\n<!-- plot_bench: {n} -->\n| stale |\n<!-- plot_bench: end -->\n\n" for n in names)
with open(doc, "w") as f:
    f.write(page)
subprocess.run([sys.executable, script, "--results", fixture, "--doc", doc], check=True)
tables = open(doc).read()
for n in names:
    check(f"Prose before {n}.\n\n<!-- plot_bench: {n} -->\n|" in tables, f"table {n} or its prose lost")
check("| stale |" not in tables, "a stale table was left")
check("<!-- plot_bench results: old -->" not in tables, "the results line was not rewritten")
section = lambda n: tables.split(f"<!-- plot_bench: {n} -->")[1].split("<!-- plot_bench: end -->")[0]
check(f"| 512 (3) | {pb.fmt3(astar)} |" in section("size_medians"),
      f"size_medians lacks the 512 row with A*'s median {astar}")
check(section("size_medians").count("\n| ") == 3, "size_medians: a header and two sizes expected")
check(f"| street (2) | " in section("cost_excess") and
      f" {pb.pct(statistics.mean(exc))} " in section("cost_excess").split("| street (2) |")[1].split("\n")[0],
      f"cost_excess lacks street's A* + HVG mean excess {statistics.mean(exc)}")
check(f" {pb.pct(max(exc))} " in section("cost_max_excess").split("| street (2) |")[1].split("\n")[0],
      "cost_max_excess lacks street's A* + HVG max excess")
check("| random2000-40-0 | 20.0 | 100 | 300 |" in section("memory"), "memory table (20, 100, 300 MB) wrong")
check(f"{pb.fmt3(want)}x faster" in section("claims"), "claims lack the A* + HVG vs Theta* speed-up")
check("| 50 (1) | 5.00 |" in section("density_medians"), "density table lacks the 50 % row, distance 5")
check("2 changed class" in section("ompl").split("| rrtconnect (2) |")[1].split(" | ")[0],
      "ompl table lacks simplifyMax's 2 class changes")
# --check-doc: the page as written passes; a changed figure in a table fails, naming the table.
ok = subprocess.run([sys.executable, script, "--results", fixture, "--check-doc", doc],
                    capture_output=True, text=True)
check(ok.returncode == 0, f"--check-doc failed on the page it wrote: {ok.stdout}{ok.stderr}")
with open(doc, "w") as f:
    f.write(tables.replace("| random2000-40-0 | 20.0 |", "| random2000-40-0 | 21.0 |"))
bad = subprocess.run([sys.executable, script, "--results", fixture, "--check-doc", doc],
                     capture_output=True, text=True)
check(bad.returncode == 1 and "memory" in bad.stdout, f"--check-doc missed a changed table: {bad.stdout}")
with open(doc, "w") as f:
    f.write("<!-- plot_bench: nosuch -->\n<!-- plot_bench: end -->\n")
unknown = subprocess.run([sys.executable, script, "--results", fixture, "--doc", doc],
                         capture_output=True, text=True)
check(unknown.returncode != 0 and "nosuch" in unknown.stderr, "an unknown table name was accepted")

# What the runtime plots claim: the 50 % point's queries (distance 5) are not joined to the 10 %
# ones, and a run of single queries claims no spread.
def groups_of(name, key):
    g = {}
    for r in rows(name):
        g.setdefault(key, []).append(r)
    return g
dens = {10: rows("density_random512-10-0.csv"), 50: rows("density_random512-50-0.csv")}
check(pb.comparable_runs([10, 50], dens) == [[10], [50]],
      f"10 % and 50 % joined: {pb.comparable_runs([10, 50], dens)}")
one = {512: [r for r in size512 if r["query"] == "0"], 1000: [r for r in big if r["query"] == "0"]}
check("no spread" in pb.spread_note(one, [512, 1000]) and "min-max" not in pb.spread_note(one, [512, 1000]),
      "single queries are titled with a spread: " + pb.spread_note(one, [512, 1000]))
check("min-max" in pb.spread_note({512: size512}, [512]), "three queries are not titled median, min-max")

if failures:
    print("FAIL:\n  " + "\n  ".join(failures))
    print("---- summary ----\n" + text)
    sys.exit(1)
print("plot_bench_test: all checks passed")
