#!/usr/bin/python3
"""The scaling plot and table of bench/batch_bench.cpp's CSV (docs/benchmarks.md, "Batches").

usage: plot_batch.py --csv FILE --image FILE.png [--table FILE.md]

Per method and job count: the median queries per second over the repetitions (bars: min-max),
the speed-up over one job, the CPU time (on a shared machine the wall time is not the planner's
alone; the CPU time is), and the peak RSS, with the memory an extra worker adds as a share of
what the one worker used beyond the process, map and scenario."""
import argparse
import csv
import statistics
import sys

try:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError:
    sys.exit("plot_batch.py: python3-matplotlib is missing (run scripts/install-deps.sh)")


def read(path):
    """The rows (dicts) and the machine lines ('# key: value') of a batch_bench CSV."""
    with open(path, newline="") as f:
        lines = f.readlines()
    machine = [l[2:].strip() for l in lines if l.startswith("# ")]
    rows = list(csv.DictReader(l for l in lines if not l.startswith("#")))
    if not rows:
        sys.exit(f"plot_batch.py: {path} has no rows")
    return rows, machine


def summarise(rows):
    """{method: {jobs: (median q/s, min, max, median peak KB, median before KB, median CPU s)}},
    in CSV order."""
    out = {}
    for r in rows:
        out.setdefault(r["method"], {}).setdefault(int(r["jobs"]), []).append(r)
    summary = {}
    for method, by_jobs in out.items():
        summary[method] = {}
        for jobs, rs in sorted(by_jobs.items()):
            qps = [float(r["queries_per_s"]) for r in rs]
            summary[method][jobs] = (
                statistics.median(qps),
                min(qps),
                max(qps),
                statistics.median(float(r["peak_rss_kb"]) for r in rs),
                statistics.median(float(r["rss_before_kb"]) for r in rs),
                statistics.median(float(r["cpu_s"]) for r in rs),
            )
    return summary


def machine_value(machine, key):
    for line in machine:
        if line.startswith(key + ":"):
            return line.split(":", 1)[1].strip()
    return "?"


def plot(summary, machine, rows, image):
    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    top = 0.0
    for method, by_jobs in summary.items():
        jobs = sorted(by_jobs)
        med = [by_jobs[j][0] for j in jobs]
        err = [[by_jobs[j][0] - by_jobs[j][1] for j in jobs], [by_jobs[j][2] - by_jobs[j][0] for j in jobs]]
        ax.errorbar(jobs, med, yerr=err, marker="o", capsize=3, label=method)
        ax.plot(jobs, [med[0] * j for j in jobs], linestyle=":", color=ax.lines[-1].get_color(), alpha=0.6)
        top = max(top, max(by_jobs[j][2] for j in jobs), max(med[0] * j for j in jobs))
    all_jobs = sorted({j for by in summary.values() for j in by})
    ax.set_xticks(all_jobs)
    ax.set_ylim(0, top * 1.1)
    ax.set_xlabel("jobs (planMany workers)")
    ax.set_ylabel("queries per second")
    reps = len({r["rep"] for r in rows})
    ax.set_title(
        f"{rows[0]['map']}, {rows[0]['queries']} scenario queries: median of {reps} runs, min-max\n"
        f"{machine_value(machine, 'cores')} cores, load {machine_value(machine, 'loadavg')}, "
        f"commit {machine_value(machine, 'git_commit')}; dotted: linear in jobs",
        fontsize=9,
    )
    ax.legend()
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(image, dpi=110)


def table(summary):
    lines = [
        "| method | jobs | queries/s (median) | speed-up over 1 job | CPU s (median) | peak RSS MB | extra worker's memory / first worker's |",
        "|---|---|---|---|---|---|---|",
    ]
    for method, by_jobs in summary.items():
        one = by_jobs[min(by_jobs)]
        own = one[3] - one[4]  # the one worker's memory beyond process, map and scenario
        for jobs, (qps, _, _, peak, _, cpu) in sorted(by_jobs.items()):
            extra = "" if jobs == 1 or own <= 0 else f"{(peak - one[3]) / (jobs - 1) / own:.2f}"
            lines.append(
                f"| {method} | {jobs} | {qps:.0f} | {qps / one[0]:.2f}x | {cpu:.3f} | {peak / 1024:.1f} | {extra} |"
            )
    return "\n".join(lines) + "\n"


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--csv", required=True)
    p.add_argument("--image", required=True)
    p.add_argument("--table")
    a = p.parse_args()
    rows, machine = read(a.csv)
    summary = summarise(rows)
    plot(summary, machine, rows, a.image)
    text = table(summary)
    if a.table:
        with open(a.table, "w") as f:
            f.write(text)
    print(text, end="")


if __name__ == "__main__":
    main()
