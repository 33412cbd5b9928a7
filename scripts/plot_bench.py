#!/usr/bin/python3
"""Plots, a markdown summary and the tables of docs/benchmarks.md from one scripts/bench.sh run.

usage: plot_bench.py --results DIR [--images DIR] [--summary FILE] [--doc FILE | --check-doc FILE]

Reads the CSV files bench.sh writes (size_*, density_*, cost_*, internals_*, memory.csv, ompl.csv;
'#' lines are the machine's description) and writes one PNG per figure (--images) and the
summary's tables (--summary). A missing experiment is skipped (its figure and table are left out).

--doc FILE rewrites, in FILE, every table between a line "<!-- plot_bench: NAME -->" and the next
"<!-- plot_bench: end -->" with the table NAME computed from the run (the prose around them is
left alone), and the line "<!-- plot_bench results: DIR -->" with the run's folder. --check-doc
FILE compares instead and exits 1 naming each table that differs, so docs cannot drift from the
CSV; without --results it reads the folder from that line (relative to the repository)."""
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


def query_count(rows):
    return len({(r["map"], r["query"]) for r in measured(rows)})


def comparable_runs(xs, groups):
    """Consecutive x values whose queries are of like length (mean start-goal distance within a
    factor 2): a line joins them; a jump in query length starts a new line."""
    runs, dist = [], {x: mean_distance(groups[x]) for x in xs}
    for x in xs:
        if runs and max(dist[x], dist[runs[-1][-1]]) <= 2 * min(dist[x], dist[runs[-1][-1]]):
            runs[-1].append(x)
        else:
            runs.append([x])
    return runs


def spread_note(groups, xs):
    """What a runtime plot's points and bars are, as its title says it."""
    if all(query_count(groups[x]) <= 1 for x in xs):
        return "one query each: no spread shown"
    return "median of n queries; bars min-max where n > 1"


def runtime_plot(groups, xs, xlabel, title, images, name, logx, show_distance=False):
    """groups: x -> rows. One line per method, log-scale y: the median over the n queries of each
    x (n under each x label), with min-max bars where n > 1. With show_distance (x is not the
    query length's cause), points whose queries are much shorter or longer than their
    neighbour's are not joined by a line."""
    rows = [r for x in xs for r in groups[x]]
    methods = order(rows, "method")
    runs = comparable_runs(xs, groups) if show_distance else [xs]
    fig, ax = plt.subplots(figsize=(8, 5.2))
    for i, m in enumerate(methods):
        shift = i - (len(methods) - 1) / 2  # methods side by side, so the bars do not overlap
        place = (lambda x: x * 10 ** (0.006 * shift)) if logx else (lambda x: x + 0.35 * shift)
        color, marker = f"C{i % 10}", MARKERS[i % len(MARKERS)]
        capped = any(r["capped"] == "1" for x in xs for r in groups[x] if r["method"] == m)
        label = m + (" (time cap hit)" if capped else "")
        for run in runs:
            px, med, lo, hi = [], [], [], []
            for x in run:
                t = [num(r["cpu_ms"]) for r in measured(groups[x]) if r["method"] == m]
                if not t:
                    continue
                px.append(place(x))
                med.append(statistics.median(t))
                lo.append(statistics.median(t) - min(t))
                hi.append(max(t) - statistics.median(t))
            if not px:
                continue
            ax.plot(px, med, marker=marker, color=color, label=label)
            label = None
            bars = [k for k, x in enumerate(run) if query_count(groups[x]) > 1 and k < len(px)]
            if bars:
                ax.errorbar([px[k] for k in bars], [med[k] for k in bars],
                            yerr=[[lo[k] for k in bars], [hi[k] for k in bars]], fmt="none",
                            ecolor=color, capsize=3)
    ax.set_yscale("log")
    if logx:
        ax.set_xscale("log")
    ax.set_xticks(xs)
    labels = []
    for x in xs:
        extra = [f"n {query_count(groups[x])}"]
        if show_distance:
            extra.append(f"d {mean_distance(groups[x]):.0f}")
        labels.append(f"{x}\n({', '.join(extra)})")
    ax.set_xticklabels(labels)
    if logx:
        ax.xaxis.set_minor_locator(matplotlib.ticker.NullLocator())
    ax.set_xlabel(xlabel)
    ax.set_ylabel("CPU time per query (ms, log scale)")
    ax.set_title(f"{title}\n({spread_note(groups, xs)})")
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


def fmt3(v):
    """Three significant digits, thousands separated: 6.00, 12.9, 106, 4,794 (the docs' tables)."""
    if v is None or math.isnan(v):
        return "-"
    if abs(v) >= 100:
        return f"{v:,.0f}"
    return f"{v:#.3g}".rstrip(".")


def pct(v, plus=True):
    """An excess in %: 0 stays "0"; others with three significant digits."""
    if math.isnan(v):
        return "-"
    if abs(v) < 5e-13:
        return "0"
    return ("+" if plus and v > 0 else "") + fmt3(v) + " %"


class Run:
    """What one experiment contributes: figures written, summary markdown, the docs' tables."""

    def __init__(self):
        self.figures, self.summary, self.tables = [], [], {}


def size_experiment(a, run):
    rows, machine = read_rows(os.path.join(a.results, "size_*.csv"))
    if machine:
        run.summary.append("Machine: " + "; ".join(machine[1:] if machine[0].startswith("paper_bench")
                                                   else machine) + "\n")
    if not rows:
        return
    groups = {}
    for r in rows:
        groups.setdefault(int(r["width"]), []).append(r)
    xs = sorted(groups)
    if a.images:
        run.figures.append(runtime_plot(groups, xs, "map size (cells a side), random maps 40 % blocked",
                                        "Runtime vs map size, far-apart pairs", a.images,
                                        "runtime_vs_size.png", True))
    run.summary.append("\n## 1. Runtime vs map size (random, 40 %)\n\n" + runtime_table(groups, xs, "size"))
    big = xs[-1]
    claims = [
        ["A* + HVG vs Theta*", f"4x faster ({big}, 40 %)", speedup(ratio(groups, big, 'A* + HVG', 'Theta*'), big)],
        ["A* + HVG vs ANYA", f"3x faster ({big}, 40 %)", speedup(ratio(groups, big, 'A* + HVG', 'ANYA'), big)],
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
    run.summary.append("\nSpeed-ups are medians over the queries of the per-query time ratio.\n\n"
                       + table(["claim", "paper", "this run"], claims))
    run.tables["claims"] = claims_table(groups, big)
    methods = order(rows, "method")
    med = lambda x, m: statistics.median(t) if (t := by_method_times(groups[x], [m])[m]) else math.nan
    run.tables["size_medians"] = table(
        ["size (pairs)"] + methods,
        [[f"{x} ({query_count(groups[x])})"] + [fmt3(med(x, m)) for m in methods] for x in xs])
    shown = [m for m in ["A* + HVG", "JPS + HVG", "Theta*", "JPS + hvgplus"] if m in methods]
    ex = {x: excess_by_query(groups[x])[0] for x in xs}
    cell = lambda x, m: (lambda e: f"+{statistics.mean(e):.3f} / {max(e):.3f} %" if e else "-")(
        [v for (mm, _), vs in ex[x].items() if mm == m for v in vs])
    run.tables["size_excess"] = table(["size"] + shown, [[x] + [cell(x, m) for m in shown] for x in xs])


def claims_table(groups, big):
    """The paper's claims beside this run's medians of per-query ratios (rows whose methods the run
    lacks are left out)."""
    med = lambda x, m: (lambda t: statistics.median(t) if t else math.nan)(
        by_method_times(groups[x], [m])[m])
    x = f"{big} x {big}"
    r_t, r_a = ratio(groups, big, "A* + HVG", "Theta*"), ratio(groups, big, "A* + HVG", "ANYA")
    j_t, j_a = ratio(groups, big, "JPS + HVG", "Theta*"), ratio(groups, big, "JPS + HVG", "ANYA")
    side = lambda ours, paper: "ahead" if ours >= paper else "behind"
    above = lambda ours, paper: "above" if ours >= paper else "below"
    rows = []
    if not math.isnan(r_t):
        rows.append([f"A* + HVG vs Theta*, {x}, 40 %", "4x faster",
                     f"{fmt3(r_t)}x faster ({fmt3(med(big, 'A* + HVG'))} ms vs {fmt3(med(big, 'Theta*'))} ms, "
                     "medians)", side(r_t, 4)])
    if not math.isnan(r_a):
        rows.append([f"A* + HVG vs ANYA, {x}, 40 %", "3x faster",
                     f"{fmt3(r_a)}x faster ({fmt3(med(big, 'A* + HVG'))} ms vs {fmt3(med(big, 'ANYA'))} ms)",
                     side(r_a, 3)])
    if not (math.isnan(j_t) or math.isnan(j_a)):
        rows.append([f"JPS + HVG vs Theta* / ANYA, {x}", "(not in the paper)",
                     f"{fmt3(j_t)}x / {fmt3(j_a)}x faster ({fmt3(med(big, 'JPS + HVG'))} ms)",
                     f"{above(j_t, 4)} the paper's 4x / {above(j_a, 3)} its 3x"])
    if 4000 in groups:
        exc, _ = excess_by_query(groups[4000])
        cls = groups[4000][0]["map"].split("/")[0]
        n = query_count(groups[4000])
        w = ratio(groups, 4000, "wA* + HVG", "ANYA")
        we = statistics.mean(exc.get(("wA* + HVG", cls), [math.nan]))
        ae = statistics.mean(exc.get(("A* + HVG", cls), [math.nan]))
        if not math.isnan(w):
            both = "ahead on both" if w >= 26 and we <= 9.1 else (
                "behind on both" if w < 26 and we > 9.1 else "ahead on one, behind on the other")
            rows.append(["wA* (w = 3) + HVG vs ANYA, random4000-40-0", "26x faster at +9.1 %",
                         f"{fmt3(w)}x faster at +{fmt3(we)} % ({n} pairs)", both])
        if not math.isnan(ae):
            rows.append(["A* + HVG's excess over ANYA, random4000-40-0", "~0.98 %",
                         f"+{fmt3(ae)} % ({n} pairs)", "ahead" if ae <= 0.98 else "behind"])
    return table(["claim", "paper", "this run (median of per-query ratios)", "ahead / behind"], rows)


def density_experiment(a, run):
    rows, _ = read_rows(os.path.join(a.results, "density_*.csv"))
    if not rows:
        return
    groups = {}
    for r in rows:
        groups.setdefault(int(re.match(r"random\d+-(\d+)-", r["map"]).group(1)), []).append(r)
    xs = sorted(groups)
    if a.images:
        run.figures.append(runtime_plot(
            groups, xs, "blocked cells (%), 512 x 512 random maps; n queries, d = mean start-goal distance",
            "Runtime vs obstacle density; no line where the mean query length jumps over 2x",
            a.images, "runtime_vs_density.png", False, show_distance=True))
    run.summary.append("\n## 2. Runtime vs density (512 x 512)\n\n" + runtime_table(groups, xs, "density %"))
    methods = order(rows, "method")
    med = lambda x, m: statistics.median(t) if (t := by_method_times(groups[x], [m])[m]) else math.nan
    run.tables["density_medians"] = table(
        ["density % (pairs)", "mean start-goal distance"] + methods,
        [[f"{x} ({query_count(groups[x])})", fmt3(mean_distance(groups[x]))] +
         [fmt3(med(x, m)) for m in methods] for x in xs])


def cost_experiment(a, run):
    rows, _ = read_rows(os.path.join(a.results, "cost_*.csv"))
    if not rows:
        return
    methods = order(rows, "method")
    classes = class_order(rows)
    exc, of_astar = excess_by_query(rows)
    times = {}
    for r in measured(rows):
        times.setdefault((r["method"], r["map"].split("/")[0]), []).append(num(r["cpu_ms"]))
    if a.images:
        run.figures += cost_plots(a.images, methods, classes, exc, of_astar, times)
    run.summary.append("\n## 3. Path cost (scenario queries spread over each map)\n\n")
    t = []
    for c in classes:
        for m in methods:
            e = exc.get((m, c))
            if not e:
                continue
            t.append([c, m, len(e), fmt(statistics.mean(e)), fmt(statistics.median(e)), fmt(max(e)),
                      fmt(statistics.mean(of_astar[(m, c)])), fmt(statistics.mean(times[(m, c)]))])
    run.summary.append(table(["class", "method", "queries", "mean excess %", "median excess %",
                              "max excess %", "% of A*'s cost", "mean ms"], t))
    others = [m for m in methods if m != "ANYA"]
    n = lambda c: len(exc.get((methods[0], c), []))
    run.tables["cost_excess"] = table(
        ["class (queries)"] + others,
        [[f"{c} ({n(c)})"] + [pct(statistics.mean(exc[(m, c)])) if (m, c) in exc else "-" for m in others]
         for c in classes])
    run.tables["cost_max_excess"] = table(
        ["class (queries)"] + others,
        [[f"{c} ({n(c)})"] + [pct(max(exc[(m, c)])) if (m, c) in exc else "-" for m in others]
         for c in classes])
    first = {}
    for r in measured(rows):
        q = int(r["query"])
        first[r["map"]] = min(first.get(r["map"], q), q)
    later = {}
    for r in measured(rows):
        if int(r["query"]) != first[r["map"]]:
            later.setdefault((r["method"], r["map"].split("/")[0]), []).append(num(r["cpu_ms"]))
    run.tables["cost_times"] = table(
        ["class"] + methods,
        [[c] + [fmt3(statistics.mean(later[(m, c)])) if later.get((m, c)) else "-" for m in methods]
         for c in classes])


def cost_plots(images, methods, classes, exc, of_astar, times):
    written = []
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
    written.append(save(fig, images, "cost_excess_box.png"))

    # The paper's measure, % of A*'s cost, as what each method saves against A*: bars from 0, so
    # their heights compare (a % of A* axis would have to start near 94 to show anything).
    fig, ax = plt.subplots(figsize=(9, 4.8))
    shown = [m for m in methods if m != "A*"]
    w = 0.8 / len(shown)
    for i, m in enumerate(shown):
        ys = [100.0 - statistics.mean(of_astar.get((m, c), [math.nan])) for c in classes]
        ax.bar([k + i * w for k in range(len(classes))], ys, w, label=m, color=f"C{(i + 1) % 10}")
    ax.set_xticks([k + 0.4 - w / 2 for k in range(len(classes))])
    ax.set_xticklabels(classes)
    ax.axhline(0, color="black", linewidth=0.8)
    ax.set_ylabel("mean length saved against A*'s path (%)")
    ax.set_title("Length saved against A* (the paper's % of A*'s cost is 100 minus this)")
    ax.legend(fontsize=8, ncol=4)
    ax.grid(True, axis="y", alpha=0.3)
    written.append(save(fig, images, "cost_percent_of_astar.png"))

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
    written.append(save(fig, images, "cost_time_tradeoff.png"))
    return written


def internals_experiment(a, run):
    rows, _ = read_rows(os.path.join(a.results, "internals_*.csv"))
    if not rows:
        return
    classes = class_order(rows)
    mean = lambda c, t, k: statistics.mean(num(r[k]) for r in rows
                                           if r["map"].split("/")[0] == c and r["threads"] == t)
    counts = [("vh", "|V_h|"), ("vv", "|V_v|"), ("vhvg", "|V_HVG|"), ("los_tests", "LOS tests"),
              ("edges_kept", "edges kept")]
    phases = [("scan_ms", "scans + V_HVG"), ("graph_ms", "edges (LOS tests)"), ("search_ms", "graph A*")]
    if a.images:
        fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(13, 4.8))
        w = 0.8 / len(counts)
        for i, (k, label) in enumerate(counts):
            ax1.bar([j + i * w for j in range(len(classes))], [mean(c, "1", k) for c in classes], w,
                    label=label)
        ax1.set_yscale("log")
        ax1.set_xticks([j + 0.4 - w / 2 for j in range(len(classes))])
        ax1.set_xticklabels(classes, rotation=30, fontsize=8)
        ax1.set_title("HVG's graph per query (mean, A*'s path)")
        ax1.legend(fontsize=8)
        ax1.grid(True, axis="y", alpha=0.3)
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
        run.figures.append(save(fig, a.images, "hvg_internals.png"))
    t = []
    for c in classes:
        n = sum(1 for r in rows if r["map"].split("/")[0] == c and r["threads"] == "1")
        t.append([c, n] + [fmt(mean(c, "1", k)) for k, _ in counts] +
                 [fmt(mean(c, "1", k)) for k, _ in phases] +
                 [fmt(mean(c, "1", "wall_ms")), fmt(mean(c, "2", "wall_ms"))])
    header = (["class", "queries"] + [l.replace("|", "\\|") for _, l in counts] +
              [l + " ms" for _, l in phases] + ["wall ms 1 thread", "wall ms 2 threads"])
    run.summary.append("\n## 4. HVG internals (means per query, on A*'s path)\n\n" + table(header, t))
    share = lambda c: 100.0 * mean(c, "1", "graph_ms") / sum(mean(c, "1", k) for k, _ in phases)
    run.tables["internals"] = table(
        ["class (queries)", "\\|V_HVG\\|", "LOS tests", "edge phase share",
         "HVG wall ms, 1 thread", "2 threads"],
        [[f"{c} ({r[1]})", fmt3(mean(c, "1", "vhvg")), fmt3(mean(c, "1", "los_tests")),
          f"{share(c):.0f} %", fmt3(mean(c, "1", "wall_ms")), fmt3(mean(c, "2", "wall_ms"))]
         for c, r in zip(classes, t)])


def memory_experiment(a, run):
    rows, _ = read_rows(os.path.join(a.results, "memory.csv"))
    if not rows:
        return
    maps = order(rows, "map")
    methods = order(rows, "method")
    mb = lambda mp, m: next((num(r["max_rss_kb"]) / 1024 for r in rows if r["map"] == mp and r["method"] == m),
                            math.nan)
    names = ["map only" if m == "none" else m for m in methods]
    if a.images:
        fig, ax = plt.subplots(figsize=(9, 4.8))
        w = 0.8 / len(maps)
        for i, mp in enumerate(maps):
            ys = [0 if math.isnan(mb(mp, m)) else mb(mp, m) for m in methods]
            ax.bar([k + i * w for k in range(len(methods))], ys, w, label=mp)
        ax.set_xticks([k + 0.4 - w / 2 for k in range(len(methods))])
        ax.set_xticklabels(names, rotation=20, fontsize=8)
        ax.set_ylabel("peak resident memory (MB)")
        ax.set_title("Peak resident memory, one process per method (GNU time -v)")
        ax.legend(fontsize=8)
        ax.grid(True, axis="y", alpha=0.3)
        run.figures.append(save(fig, a.images, "memory.png"))
    t = [[mp] + [fmt(mb(mp, m)) for m in methods] for mp in maps]
    run.summary.append("\n## 5. Peak resident memory (MB, one query per process)\n\n" +
                       table(["map"] + names, t))
    run.tables["memory"] = table(["map"] + names, [[mp] + [fmt3(mb(mp, m)) for m in methods] for mp in maps])


def ompl_experiment(a, run):
    rows, _ = read_rows(os.path.join(a.results, "ompl.csv"))
    if not rows:
        return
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
    if a.images:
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
        run.figures.append(save(fig, a.images, "ompl_simplifiers.png"))
    t = [[pl, m, stat[(pl, m)]["n"], fmt(stat[(pl, m)]["gain"]), fmt(stat[(pl, m)]["ms"]),
          stat[(pl, m)]["changed"], stat[(pl, m)]["invalid"]] for pl in planners for m in methods]
    run.summary.append("\n## 6. OMPL simplifiers (street 512)\n\n" + table(
        ["planner", "method", "paths", "length saved %", "mean ms", "changed homology class", "invalid"], t))
    shown = [m for m in ["simplifyMax", "hvg", "hvgWithShortcuts"] if m in methods]
    names = {"hvg": "`hvg()`", "hvgWithShortcuts": "`hvgWithShortcuts()`"}
    cell = lambda st: f"-{fmt3(st['gain'])} %, {fmt3(st['ms'])} ms, {st['changed']} changed class"
    run.tables["ompl"] = table(
        ["planner (paths)"] + [names.get(m, m) for m in shown],
        [[f"{pl} ({stat[(pl, shown[0])]['n']})"] + [cell(stat[(pl, m)]) for m in shown] for pl in planners])
    run.tables["ompl_invalid"] = table(
        ["planner", "invalid paths, any simplifier"],
        [[pl, sum(stat[(pl, m)]["invalid"] for m in methods)] for pl in planners])


MARK = re.compile(r"^<!-- plot_bench: ([a-z_]+) -->$")
END = "<!-- plot_bench: end -->"
RESULTS = re.compile(r"^<!-- plot_bench results: (\S+) -->$")


def doc_with_tables(text, tables, results):
    """text with every marked table replaced by the run's; raises on unknown or unclosed ones."""
    out, lines, i = [], text.split("\n"), 0
    while i < len(lines):
        line = lines[i]
        if RESULTS.match(line):
            out.append(f"<!-- plot_bench results: {results} -->")
            i += 1
            continue
        m = MARK.match(line)
        if not m:
            out.append(line)
            i += 1
            continue
        name = m.group(1)
        if name not in tables:
            raise SystemExit(f"plot_bench.py: the doc asks for table '{name}', which this run does not "
                             f"have (it has: {', '.join(sorted(tables)) or 'none'})")
        j = i + 1
        while j < len(lines) and lines[j] != END:
            j += 1
        if j == len(lines):
            raise SystemExit(f"plot_bench.py: table '{name}' (line {i + 1}) has no '{END}'")
        out += [line] + tables[name].rstrip("\n").split("\n") + [END]
        i = j + 1
    return "\n".join(out)


def repository_relative(path):
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    full = os.path.abspath(path)
    return os.path.relpath(full, root) if full.startswith(root + os.sep) else full


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--results")
    p.add_argument("--images")
    p.add_argument("--summary")
    g = p.add_mutually_exclusive_group()
    g.add_argument("--doc", help="rewrite the marked tables of this markdown file")
    g.add_argument("--check-doc", help="exit 1 if the marked tables of this file differ from the run's")
    a = p.parse_args()
    if not a.results and a.check_doc:
        found = [RESULTS.match(l) for l in open(a.check_doc).read().split("\n")]
        found = [m.group(1) for m in found if m]
        if not found:
            p.error(f"{a.check_doc} names no results folder (<!-- plot_bench results: DIR -->); give --results")
        root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
        a.results = os.path.join(root, found[0])
    if not a.results:
        p.error("--results is required")
    if a.images:
        os.makedirs(a.images, exist_ok=True)
    run = Run()
    run.summary += ["# Benchmark summary\n", f"Results: `{os.path.basename(os.path.normpath(a.results))}`. "
                    "Times are thread CPU times per query (ms); HVG runs on one thread.\n"]
    for experiment in (size_experiment, density_experiment, cost_experiment, internals_experiment,
                       memory_experiment, ompl_experiment):
        experiment(a, run)
    run.summary.append("\nFigures: " + ", ".join(f"`{os.path.basename(w)}`" for w in run.figures) + "\n")
    if a.summary:
        with open(a.summary, "w") as f:
            f.write("\n".join(run.summary))
    results = repository_relative(a.results)
    if a.doc:
        text = open(a.doc).read()
        new = doc_with_tables(text, run.tables, results)
        with open(a.doc, "w") as f:
            f.write(new)
        print(f"plot_bench.py: the tables of {a.doc} written from {results}")
    if a.check_doc:
        text = open(a.check_doc).read()
        new = doc_with_tables(text, run.tables, results)
        if new != text:
            old_lines, new_lines = text.split("\n"), new.split("\n")
            bad = sorted({MARK.match(l).group(1) for l in old_lines if MARK.match(l)} -
                         {MARK.match(l).group(1) for k, l in enumerate(new_lines) if MARK.match(l)
                          and l in old_lines and table_text(old_lines, l) == table_text(new_lines, l)})
            print(f"plot_bench.py: {a.check_doc}: tables differ from {results}: {', '.join(bad) or 'results line'}"
                  f" (run scripts/plot_bench.py --results {results} --doc {a.check_doc})")
            sys.exit(1)
        print(f"plot_bench.py: the tables of {a.check_doc} match {results}")
    if a.images:
        print(f"plot_bench.py: {len(run.figures)} figures in {a.images}" +
              (f", summary {a.summary}" if a.summary else ""))


def table_text(lines, marker):
    i = lines.index(marker)
    j = lines.index(END, i)
    return lines[i:j]


if __name__ == "__main__":
    main()
