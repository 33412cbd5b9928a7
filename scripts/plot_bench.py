#!/usr/bin/python3
"""Plots and a markdown summary from one scripts/bench.sh run (docs/benchmarks.md).

usage: plot_bench.py --results DIR --images DIR --summary FILE

Reads the CSV files bench.sh writes (size_*, density_*, cost_*, internals_*, memory.csv, ompl.csv;
'#' lines are the machine's description) and writes one PNG per figure plus the summary's tables.
A missing experiment is skipped (its figure and table are left out)."""
import argparse
import csv
import glob
import math
import os
import re
import statistics
import sys

try:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import matplotlib.ticker
except ImportError:
    sys.exit("plot_bench.py: python3-matplotlib is missing (run scripts/install-deps.sh)")

MARKERS = "os^Dv<>pP*hX"


def read_rows(pattern):
    """All rows of the files matching pattern (dicts), and the machine lines of the first file."""
    rows, machine = [], []
    for path in sorted(glob.glob(pattern)):
        with open(path, newline="") as f:
            lines = f.readlines()
        if not machine:
            machine = [l[2:].strip() for l in lines if l.startswith("# ")]
        rows += list(csv.DictReader(l for l in lines if not l.startswith("#")))
    return rows, machine


def num(text):
    return float(text) if text not in ("", None) else math.nan


CLASS_ORDER = ["street", "random", "room", "maze", "bg512"]


def class_order(rows):
    """The map classes of rows (label "class/map"), in the paper's order, then any others."""
    seen = {r["map"].split("/")[0] for r in rows}
    return [c for c in CLASS_ORDER if c in seen] + sorted(seen - set(CLASS_ORDER))


def order(rows, key):
    """Distinct values of key in first-seen order (the C++ method table's order)."""
    seen = []
    for r in rows:
        if r[key] not in seen:
            seen.append(r[key])
    return seen


def fmt(v, digits=3):
    if v is None or (isinstance(v, float) and math.isnan(v)):
        return "-"
    if abs(v) >= 100:
        return f"{v:,.0f}"
    return f"{v:.{digits}g}" if abs(v) < 1 else f"{v:.{digits}f}".rstrip("0").rstrip(".")


def speedup(v, where):
    return f"{fmt(v)}x ({where})" if not math.isnan(v) else "-"


def table(header, rows):
    out = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    out += ["| " + " | ".join(str(c) for c in r) + " |" for r in rows]
    return "\n".join(out) + "\n"


def save(fig, images, name):
    path = os.path.join(images, name)
    fig.savefig(path, dpi=110, bbox_inches="tight")
    plt.close(fig)
    return path


def measured(rows):
    return [r for r in rows if r["found"] == "1" and r["cpu_ms"] != ""]


def by_method_times(rows, methods):
    return {m: [num(r["cpu_ms"]) for r in measured(rows) if r["method"] == m] for m in methods}


def mean_distance(rows):
    ends = {(r["map"], r["query"]): (r["start"], r["goal"]) for r in rows}
    return statistics.mean(math.dist(*(tuple(map(float, e.split())) for e in v)) for v in ends.values())


def runtime_plot(groups, xs, xlabel, title, images, name, logx, show_distance=False):
    """groups: x -> rows. Medians with min-max bars, one line per method, log-scale y."""
    rows = [r for x in xs for r in groups[x]]
    methods = order(rows, "method")
    fig, ax = plt.subplots(figsize=(8, 5.2))
    for i, m in enumerate(methods):
        shift = i - (len(methods) - 1) / 2  # methods side by side, so the bars do not overlap
        place = (lambda x: x * 10 ** (0.006 * shift)) if logx else (lambda x: x + 0.35 * shift)
        px, med, lo, hi = [], [], [], []
        for x in xs:
            t = [num(r["cpu_ms"]) for r in measured(groups[x]) if r["method"] == m]
            if not t:
                continue
            px.append(place(x))
            med.append(statistics.median(t))
            lo.append(statistics.median(t) - min(t))
            hi.append(max(t) - statistics.median(t))
        capped = any(r["capped"] == "1" for x in xs for r in groups[x] if r["method"] == m)
        ax.errorbar(px, med, yerr=[lo, hi], marker=MARKERS[i % len(MARKERS)], capsize=3,
                    label=m + (" (time cap hit)" if capped else ""))
    ax.set_yscale("log")
    if logx:
        ax.set_xscale("log")
    ax.set_xticks(xs)
    ax.set_xticklabels([f"{x}\n(d {mean_distance(groups[x]):.0f})" if show_distance else str(x) for x in xs])
    if logx:
        ax.xaxis.set_minor_locator(matplotlib.ticker.NullLocator())
    ax.set_xlabel(xlabel)
    ax.set_ylabel("CPU time per query (ms, log scale)")
    ax.set_title(title)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    return save(fig, images, name)


def runtime_table(groups, xs, xlabel):
    rows = [r for x in xs for r in groups[x]]
    methods = order(rows, "method")
    out = []
    for x in xs:
        t = by_method_times(groups[x], methods)
        n = len({(r["map"], r["query"]) for r in measured(groups[x])})
        dist = mean_distance(groups[x])
        out.append([x, n, fmt(dist)] + [fmt(statistics.median(t[m])) if t[m] else "capped" for m in methods])
    return table([xlabel, "queries", "mean start-goal distance"] + [m + " (median ms)" for m in methods], out)


def ratio(groups, x, a, b):
    """Median over queries of time(b) / time(a) on the same query: how many times a is faster."""
    per = {}
    for r in measured(groups.get(x, [])):
        per.setdefault((r["map"], r["query"]), {})[r["method"]] = num(r["cpu_ms"])
    q = [v[b] / v[a] for v in per.values() if a in v and b in v and v[a] > 0]
    return statistics.median(q) if q else math.nan


def excess_by_query(rows):
    """(method, class) -> [excess over ANYA in %], and -> [length / A*'s length in %]."""
    per = {}
    for r in measured(rows):
        per.setdefault((r["map"], r["query"]), {})[r["method"]] = r
    exc, of_astar = {}, {}
    for (label, _), ms in per.items():
        cls = label.split("/")[0]
        if "ANYA" not in ms:
            continue
        opt = num(ms["ANYA"]["length"])
        for m, r in ms.items():
            exc.setdefault((m, cls), []).append(100.0 * (num(r["length"]) / opt - 1.0))
            if "A*" in ms:
                of_astar.setdefault((m, cls), []).append(
                    100.0 * num(r["length"]) / num(ms["A*"]["length"]))
    return exc, of_astar


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--results", required=True)
    p.add_argument("--images", required=True)
    p.add_argument("--summary", required=True)
    a = p.parse_args()
    os.makedirs(a.images, exist_ok=True)
    R = lambda pat: os.path.join(a.results, pat)
    md = ["# Benchmark summary\n", f"Results: `{os.path.basename(os.path.normpath(a.results))}`. "
          "Times are thread CPU times per query (ms); HVG runs on one thread.\n"]
    written = []

    # 1. Runtime vs map size.
    rows, machine = read_rows(R("size_*.csv"))
    if machine:
        md.append("Machine: " + "; ".join(machine[1:] if machine[0].startswith("paper_bench") else machine) + "\n")
    if rows:
        groups = {}
        for r in rows:
            groups.setdefault(int(r["width"]), []).append(r)
        xs = sorted(groups)
        written.append(runtime_plot(groups, xs, "map size (cells a side), random maps 40 % blocked",
                                    "Runtime vs map size (far-apart pairs; median, min-max)",
                                    a.images, "runtime_vs_size.png", True))
        md.append("\n## 1. Runtime vs map size (random, 40 %)\n\n" + runtime_table(groups, xs, "size"))
        big = xs[-1]
        claims = [
            ["A* + HVG vs Theta*", "4x faster (6000, 40 %)", speedup(ratio(groups, big, 'A* + HVG', 'Theta*'), big)],
            ["A* + HVG vs ANYA", "3x faster (6000, 40 %)", speedup(ratio(groups, big, 'A* + HVG', 'ANYA'), big)],
            ["JPS + HVG vs Theta*", "-", speedup(ratio(groups, big, 'JPS + HVG', 'Theta*'), big)],
            ["JPS + HVG vs ANYA", "-", speedup(ratio(groups, big, 'JPS + HVG', 'ANYA'), big)],
        ]
        if 4000 in groups:
            exc, _ = excess_by_query(groups[4000])
            cls = groups[4000][0]["map"].split("/")[0]
            claims.append(["wA* + HVG vs ANYA", "26x faster at +9.1 % (random4000-40-0)",
                           f"{fmt(ratio(groups, 4000, 'wA* + HVG', 'ANYA'))}x at "
                           f"+{fmt(statistics.mean(exc.get(('wA* + HVG', cls), [math.nan])))} %"])
            claims.append(["A* + HVG over ANYA's length", "~0.98 % (random4000-40-0)",
                           f"+{fmt(statistics.mean(exc.get(('A* + HVG', cls), [math.nan])))} %"])
        md.append("\nSpeed-ups are medians over the queries of the per-query time ratio.\n\n"
                  + table(["claim", "paper", "this run"], claims))

    # 2. Runtime vs density.
    rows, _ = read_rows(R("density_*.csv"))
    if rows:
        groups = {}
        for r in rows:
            groups.setdefault(int(re.match(r"random\d+-(\d+)-", r["map"]).group(1)), []).append(r)
        xs = sorted(groups)
        written.append(runtime_plot(groups, xs, "blocked cells (%), 512 x 512 random maps; d = mean start-goal distance",
                                    "Runtime vs obstacle density (median, min-max)\n"
                                    "(at 50 % the connected pieces are small, so are the queries)",
                                    a.images, "runtime_vs_density.png", False, show_distance=True))
        md.append("\n## 2. Runtime vs density (512 x 512)\n\n" + runtime_table(groups, xs, "density %"))

    # 3. Path cost.
    rows, _ = read_rows(R("cost_*.csv"))
    if rows:
        methods = order(rows, "method")
        classes = class_order(rows)
        exc, of_astar = excess_by_query(rows)
        others = [m for m in methods if m != "ANYA"]
        fig, axes = plt.subplots(1, len(classes), figsize=(3.2 * len(classes), 4.6), sharey=False)
        axes = axes if len(classes) > 1 else [axes]
        for ax, c in zip(axes, classes):
            ax.boxplot([exc.get((m, c), [0]) for m in others], labels=others, showfliers=True)
            ax.set_title(c)
            ax.tick_params(axis="x", rotation=70, labelsize=8)
            ax.set_yscale("symlog", linthresh=0.1)
            ax.yaxis.set_major_formatter(matplotlib.ticker.FormatStrFormatter("%g"))
            ax.grid(True, axis="y", alpha=0.3)
        axes[0].set_ylabel("excess length over ANYA's optimum (%, symlog)")
        fig.suptitle("Path cost over the optimum, per map class (scenario queries)")
        written.append(save(fig, a.images, "cost_excess_box.png"))

        fig, ax = plt.subplots(figsize=(9, 4.8))
        w = 0.8 / len(methods)
        for i, m in enumerate(methods):
            ys = [statistics.mean(of_astar.get((m, c), [math.nan])) for c in classes]
            ax.bar([k + i * w for k in range(len(classes))], ys, w, label=m)
        ax.set_xticks([k + 0.4 - w / 2 for k in range(len(classes))])
        ax.set_xticklabels(classes)
        lo = min(statistics.mean(v) for v in of_astar.values())
        hi = max(statistics.mean(v) for v in of_astar.values())
        ax.set_ylim(max(0, math.floor(lo) - 1), math.ceil(hi) + 0.5)
        ax.axhline(100, color="black", linewidth=0.8)
        ax.set_ylabel("mean path cost, % of A*'s")
        ax.set_title("Path cost as % of A*'s cost (the paper's measure)")
        ax.legend(fontsize=8, ncol=4)
        ax.grid(True, axis="y", alpha=0.3)
        written.append(save(fig, a.images, "cost_percent_of_astar.png"))

        times = {}
        for r in measured(rows):
            times.setdefault((r["method"], r["map"].split("/")[0]), []).append(num(r["cpu_ms"]))
        fig, axes = plt.subplots(1, len(classes), figsize=(3.4 * len(classes), 4.6))
        axes = axes if len(classes) > 1 else [axes]
        for ax, c in zip(axes, classes):
            for i, m in enumerate(methods):
                if (m, c) in times:
                    ax.scatter(statistics.mean(times[(m, c)]), statistics.mean(exc[(m, c)]),
                               marker=MARKERS[i % len(MARKERS)], s=50, label=m)
            ax.set_xscale("log")
            ax.xaxis.set_major_locator(matplotlib.ticker.LogLocator(subs=(1, 2, 5)))
            ax.xaxis.set_major_formatter(matplotlib.ticker.FormatStrFormatter("%g"))
            ax.xaxis.set_minor_formatter(matplotlib.ticker.NullFormatter())
            ax.set_yscale("symlog", linthresh=0.1)
            top = max(statistics.mean(exc[(m, c)]) for m in methods if (m, c) in exc)
            ts = [statistics.mean(times[(m, c)]) for m in methods if (m, c) in times]
            ax.set_xlim(min(ts) / 1.6, max(max(ts) * 1.6, min(ts) * 6))  # half a decade at least
            ax.set_ylim(-0.01, max(0.2, top * 1.6))
            ax.yaxis.set_major_formatter(matplotlib.ticker.FormatStrFormatter("%g"))
            ax.set_title(c)
            ax.set_xlabel("mean CPU ms per query (log)")
            ax.grid(True, which="both", alpha=0.3)
        axes[0].set_ylabel("mean excess over ANYA (%, symlog)")
        axes[-1].legend(fontsize=8, loc="upper left", bbox_to_anchor=(1.02, 1.0))
        fig.suptitle("Cost / time trade-off per method (lower left is better)")
        written.append(save(fig, a.images, "cost_time_tradeoff.png"))

        md.append("\n## 3. Path cost (scenario queries spread over each map)\n\n")
        t = []
        for c in classes:
            for m in methods:
                e = exc.get((m, c))
                if not e:
                    continue
                t.append([c, m, len(e), fmt(statistics.mean(e)), fmt(statistics.median(e)), fmt(max(e)),
                          fmt(statistics.mean(of_astar[(m, c)])), fmt(statistics.mean(times[(m, c)]))])
        md.append(table(["class", "method", "queries", "mean excess %", "median excess %", "max excess %",
                         "% of A*'s cost", "mean ms"], t))

    # 4. HVG internals.
    rows, _ = read_rows(R("internals_*.csv"))
    if rows:
        classes = class_order(rows)
        mean = lambda c, t, k: statistics.mean(num(r[k]) for r in rows
                                               if r["map"].split("/")[0] == c and r["threads"] == t)
        counts = [("vh", "|V_h|"), ("vv", "|V_v|"), ("vhvg", "|V_HVG|"), ("los_tests", "LOS tests"),
                  ("edges_kept", "edges kept")]
        fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(13, 4.8))
        w = 0.8 / len(counts)
        for i, (k, label) in enumerate(counts):
            ax1.bar([j + i * w for j in range(len(classes))], [mean(c, "1", k) for c in classes], w, label=label)
        ax1.set_yscale("log")
        ax1.set_xticks([j + 0.4 - w / 2 for j in range(len(classes))])
        ax1.set_xticklabels(classes, rotation=30, fontsize=8)
        ax1.set_title("HVG's graph per query (mean, A*'s path)")
        ax1.legend(fontsize=8)
        ax1.grid(True, axis="y", alpha=0.3)
        phases = [("scan_ms", "scans + V_HVG"), ("graph_ms", "edges (LOS tests)"), ("search_ms", "graph A*")]
        for j, c in enumerate(classes):
            for t, off in (("1", -0.2), ("2", 0.2)):
                total = sum(mean(c, t, k) for k, _ in phases)
                bottom = 0.0
                for i, (k, label) in enumerate(phases):
                    v = 100.0 * mean(c, t, k) / total if total > 0 else 0.0
                    ax2.bar(j + off, v, 0.38, bottom=bottom, color=f"C{i}", alpha=1.0 if t == "1" else 0.55,
                            label=label if j == 0 and t == "1" else None)
                    bottom += v
                ax2.text(j + off, 101, f"{fmt(total, 2)}", ha="center", va="bottom", fontsize=7, rotation=90)
        ax2.set_xticks(range(len(classes)))
        ax2.set_xticklabels(classes, rotation=30, fontsize=8)
        ax2.set_ylim(0, 125)
        ax2.set_yticks(range(0, 101, 20))
        ax2.set_ylabel("share of HVG's time (%); left bar 1 thread, right 2")
        ax2.set_title("HVG's time per phase (total ms above each bar)")
        ax2.legend(fontsize=8, loc="upper left", bbox_to_anchor=(1.0, 1.0))
        written.append(save(fig, a.images, "hvg_internals.png"))
        t = []
        for c in classes:
            n = sum(1 for r in rows if r["map"].split("/")[0] == c and r["threads"] == "1")
            t.append([c, n] + [fmt(mean(c, "1", k)) for k, _ in counts] +
                     [fmt(mean(c, "1", k)) for k, _ in phases] +
                     [fmt(mean(c, "1", "wall_ms")), fmt(mean(c, "2", "wall_ms"))])
        md.append("\n## 4. HVG internals (means per query, on A*'s path)\n\n" + table(
            ["class", "queries"] + [l.replace("|", "\\|") for _, l in counts] + [l + " ms" for _, l in phases] +
            ["wall ms 1 thread", "wall ms 2 threads"], t))

    # 5. Memory.
    path = R("memory.csv")
    if os.path.exists(path):
        rows, _ = read_rows(path)
        maps = order(rows, "map")
        methods = [m for m in order(rows, "method")]
        fig, ax = plt.subplots(figsize=(9, 4.8))
        w = 0.8 / len(maps)
        for i, mp in enumerate(maps):
            ys = [next((num(r["max_rss_kb"]) / 1024 for r in rows if r["map"] == mp and r["method"] == m), 0)
                  for m in methods]
            ax.bar([k + i * w for k in range(len(methods))], ys, w, label=mp)
        ax.set_xticks([k + 0.4 - w / 2 for k in range(len(methods))])
        ax.set_xticklabels(["map only" if m == "none" else m for m in methods], rotation=20, fontsize=8)
        ax.set_ylabel("peak resident memory (MB)")
        ax.set_title("Peak resident memory, one process per method (GNU time -v)")
        ax.legend(fontsize=8)
        ax.grid(True, axis="y", alpha=0.3)
        written.append(save(fig, a.images, "memory.png"))
        t = [[mp] + [fmt(next((num(r["max_rss_kb"]) / 1024 for r in rows if r["map"] == mp and r["method"] == m),
                              math.nan)) for m in methods] for mp in maps]
        md.append("\n## 5. Peak resident memory (MB, one query per process)\n\n" +
                  table(["map"] + ["map only" if m == "none" else m for m in methods], t))

    # 6. OMPL.
    path = R("ompl.csv")
    if os.path.exists(path):
        rows, _ = read_rows(path)
        planners = order(rows, "planner")
        methods = [m for m in order(rows, "method") if not m.startswith("raw ")]
        stat = {}
        for pl in planners:
            raw = {(r["map"], r["query"]): num(r["length"]) for r in rows
                   if r["planner"] == pl and r["method"].startswith("raw ")}
            for m in methods:
                sel = [r for r in rows if r["planner"] == pl and r["method"] == m]
                stat[(pl, m)] = dict(
                    n=len(sel),
                    gain=statistics.mean(100 * (1 - num(r["length"]) / raw[(r["map"], r["query"])]) for r in sel),
                    ms=statistics.mean(num(r["ms"]) for r in sel),
                    changed=sum(r["changed_class"] == "1" for r in sel),
                    invalid=sum(r["invalid"] == "1" for r in sel))
        fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(12, 4.6))
        w = 0.8 / len(planners)
        for i, pl in enumerate(planners):
            xs = [k + i * w for k in range(len(methods))]
            ax1.bar(xs, [stat[(pl, m)]["gain"] for m in methods], w, label=pl)
            ax2.bar(xs, [stat[(pl, m)]["ms"] for m in methods], w, label=pl)
        for ax in (ax1, ax2):
            ax.set_xticks([k + 0.4 - w / 2 for k in range(len(methods))])
            ax.set_xticklabels(methods, rotation=20, fontsize=8)
            ax.grid(True, axis="y", alpha=0.3)
            ax.legend(fontsize=8)
        ax1.set_ylabel("mean length saved vs the planner's path (%)")
        ax2.set_ylabel("mean time per path (ms, log)")
        ax2.set_yscale("log")
        fig.suptitle("OMPL simplifiers on sampling-based paths, street 512 maps")
        written.append(save(fig, a.images, "ompl_simplifiers.png"))
        t = [[pl, m, stat[(pl, m)]["n"], fmt(stat[(pl, m)]["gain"]), fmt(stat[(pl, m)]["ms"]),
              stat[(pl, m)]["changed"], stat[(pl, m)]["invalid"]] for pl in planners for m in methods]
        md.append("\n## 6. OMPL simplifiers (street 512)\n\n" + table(
            ["planner", "method", "paths", "length saved %", "mean ms", "changed homology class",
             "invalid"], t))

    md.append("\nFigures: " + ", ".join(f"`{os.path.basename(w)}`" for w in written) + "\n")
    with open(a.summary, "w") as f:
        f.write("\n".join(md))
    print(f"plot_bench.py: {len(written)} figures in {a.images}, summary {a.summary}")


if __name__ == "__main__":
    main()
