#!/usr/bin/python3
"""scripts/plot_batch.py on a CSV this test writes: the PNG has something drawn on it, and the
table holds the medians, speed-ups and memory shares computed here from the rows.
usage: plot_batch_test.py SOURCE_DIR WORK_DIR"""
import os
import shutil
import subprocess
import sys

try:
    import matplotlib.image
except ImportError:
    sys.exit("FAIL: python3-matplotlib is missing: run scripts/install-deps.sh")

src, work = sys.argv[1], sys.argv[2]
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
csv = os.path.join(work, "batch.csv")
# map,method,jobs,rep,queries,found,wall_s,queries_per_s,cpu_s,peak_rss_kb,rss_before_kb,path_hash
rows = [
    ("jps+hvg", 1, 0, 100.0, 10240, 2048),
    ("jps+hvg", 2, 0, 190.0, 16384, 2048),
    ("jps+hvg", 1, 1, 110.0, 10240, 2048),
    ("jps+hvg", 2, 1, 200.0, 16384, 2048),
    ("jps+hvg", 1, 2, 90.0, 10240, 2048),
    ("jps+hvg", 2, 2, 150.0, 16384, 2048),
    ("astar+hvg", 1, 0, 50.0, 8192, 2048),
    ("astar+hvg", 2, 0, 95.0, 14336, 2048),
]
with open(csv, "w") as f:
    f.write("# cores: 2\n# loadavg: 0.1 0.1 0.1\n# git_commit: abc1234\n")
    f.write("map,method,jobs,rep,queries,found,wall_s,queries_per_s,cpu_s,peak_rss_kb,rss_before_kb,path_hash\n")
    for method, jobs, rep, qps, peak, before in rows:
        f.write(f"Berlin_0_512.map,{method},{jobs},{rep},1870,1870,{1870 / qps},{qps},1.0,{peak},{before},42\n")
image = os.path.join(work, "batch.png")
table = os.path.join(work, "batch.md")
subprocess.run([sys.executable, os.path.join(src, "scripts", "plot_batch.py"), "--csv", csv,
                "--image", image, "--table", table], check=True, stdout=subprocess.DEVNULL)
failures = []
pixels = matplotlib.image.imread(image)
if pixels.shape[0] < 200 or (pixels[..., :3] < 0.5).sum() < 1000:
    failures.append("the PNG looks empty")
text = open(table).read()
# jps+hvg: medians 100 (1 job) and 190 (2 jobs): 1.90x; the extra worker: (16384 - 10240) KB
# against the first worker's 10240 - 2048 KB: 0.75. astar+hvg: 95 / 50 = 1.90x, 6144 / 6144 = 1.00.
for line in ["| jps+hvg | 1 | 100 | 1.00x | 1.000 | 10.0 |  |",
             "| jps+hvg | 2 | 190 | 1.90x | 1.000 | 16.0 | 0.75 |",
             "| astar+hvg | 2 | 95 | 1.90x | 1.000 | 14.0 | 1.00 |"]:
    if line not in text:
        failures.append(f"missing table line {line!r} in:\n{text}")
if failures:
    print("FAIL:\n" + "\n".join(failures))
    sys.exit(1)
print("plot_batch_test: 1 passed, 0 failed")
