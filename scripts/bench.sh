#!/usr/bin/env bash
# The paper's experiments in one command (docs/benchmarks.md): builds Release, runs every
# experiment one after the other (never two timing runs at once) and writes CSV, plots and a
# summary. The full run writes under bench/results/<UTC date>/, draws the plots into
# docs/images/bench/ and rewrites the tables of docs/benchmarks.md from its CSV; a quick run
# writes everything under bench/results/quick-<UTC date>/ and touches no committed figure.
#   bash scripts/bench.sh [--quick] [--pairs N] [--per-map N] [--only LIST] [--no-plots]
#     --quick      a smoke run (under 10 minutes on 2 cores): one pair on the big maps, fewer queries
#     --pairs N    far-apart pairs per generated map in experiments 1 and 2 (default: by size)
#     --per-map N  scenario queries per map in experiments 3 and 4
#     --only LIST  comma-separated subset of: size,density,cost,internals,memory,ompl,batch
# Environment: HVG_SHARED_MAPS (default ../shared/maps beside the checkout), HVG_BUILD_DIR
# (default build/, which must be a Release build), HVG_BENCH_OUT (the CSV folder),
# HVG_BENCH_IMAGES (the plots' folder). With either set, or --only, docs/ is left alone.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"

QUICK=0
PAIRS=""
PER_MAP=""
ONLY="size,density,cost,internals,memory,ompl,batch"
PLOTS=1
while [ $# -gt 0 ]; do
  case "$1" in
    --quick) QUICK=1 ;;
    --pairs) PAIRS="$2"; shift ;;
    --per-map) PER_MAP="$2"; shift ;;
    --only) ONLY="$2"; shift ;;
    --no-plots) PLOTS=0 ;;
    -h|--help) sed -n '2,15p' "$0"; exit 0 ;;
    *) echo "bench.sh: unknown option $1 (see --help)" >&2; exit 2 ;;
  esac
  shift
done
wants() { [[ ",$ONLY," == *",$1,"* ]]; }

# Packages (matplotlib for the plots, GNU time for the memory runs, the build's): installed by
# install-deps.sh only if missing.
bash "$ROOT/scripts/install-deps.sh"

BUILD="${HVG_BUILD_DIR:-$ROOT/build}"
if [ -f "$BUILD/CMakeCache.txt" ] && ! grep -q '^CMAKE_BUILD_TYPE:STRING=Release$' "$BUILD/CMakeCache.txt"; then
  echo "bench.sh: $BUILD is not a Release build; set HVG_BUILD_DIR to another folder" >&2
  exit 2
fi
HVG_BUILD_DIR="$BUILD" bash "$ROOT/scripts/build.sh" paper_bench simplify_bench batch_bench hvg_cli
BIN="$BUILD/bin"

MAPS="${HVG_SHARED_MAPS:-$ROOT/../shared/maps}"
if [ ! -d "$MAPS/street/512" ]; then
  echo "bench.sh: no shared maps at $MAPS (set HVG_SHARED_MAPS)" >&2
  exit 2
fi
DAY="$(date -u +%Y-%m-%d)"
if [ $QUICK = 1 ]; then
  OUT="${HVG_BENCH_OUT:-$ROOT/bench/results/quick-$DAY}"
  IMAGES="${HVG_BENCH_IMAGES:-$OUT/images}"
else
  OUT="${HVG_BENCH_OUT:-$ROOT/bench/results/$DAY}"
  IMAGES="${HVG_BENCH_IMAGES:-$ROOT/docs/images/bench}"
fi
# Only a full run of every experiment into the default folders updates what docs/ shows.
UPDATE_DOCS=0
if [ $QUICK = 0 ] && [ -z "${HVG_BENCH_OUT:-}" ] && [ -z "${HVG_BENCH_IMAGES:-}" ] &&
   [ "$ONLY" = "size,density,cost,internals,memory,ompl,batch" ] && [ -z "$PAIRS$PER_MAP" ]; then
  UPDATE_DOCS=1
fi
CACHE="$ROOT/bench/results/maps"  # generated maps: deterministic, so made once
mkdir -p "$OUT" "$CACHE"
HVG_GIT_COMMIT="$(git -C "$ROOT" rev-parse --short HEAD 2>/dev/null || echo unknown)"
if [ -n "$(git -C "$ROOT" status --porcelain --untracked-files=no 2>/dev/null)" ]; then
  HVG_GIT_COMMIT="$HVG_GIT_COMMIT+dirty"
fi
export HVG_GIT_COMMIT
T0=$SECONDS
step() { printf '[bench %3d:%02d] %s\n' $(((SECONDS - T0) / 60)) $(((SECONDS - T0) % 60)) "$*"; }
step "results in $OUT ($( [ $QUICK = 1 ] && echo quick || echo full ) run, commit $HVG_GIT_COMMIT, load $(cut -d' ' -f1-3 /proc/loadavg))"

# genmap SIZE DENSITY -> path of the cached random map (hvg gen, seed 0)
genmap() {
  local f="$CACHE/random$1-$2-0.map"
  if [ ! -f "$f" ]; then
    step "generating random$1-$2-0" >&2
    "$BIN/hvg" gen --size "$1" --density "$2" --seed 0 --out "$f" > /dev/null
  fi
  echo "$f"
}

# Query counts: far pairs per size (experiment 1), per density map (2), scenario queries per map.
if [ $QUICK = 1 ]; then
  SIZES="512 1000 2000 4000 6000"; declare -A FAR=([512]=8 [1000]=4 [2000]=2 [4000]=1 [6000]=1)
  DENSITY_MAPS=1; DENSITY_PAIRS=5; COST_PER_MAP=3; INT_PER_MAP=1; MEM_SIZES="2000"
  OMPL_QUERIES=1; OMPL_LIMIT=0.2; CAP_MS=20000
else
  SIZES="512 1000 2000 4000 6000"; declare -A FAR=([512]=40 [1000]=30 [2000]=25 [4000]=18 [6000]=12)
  DENSITY_MAPS=3; DENSITY_PAIRS=10; COST_PER_MAP=10; INT_PER_MAP=3; MEM_SIZES="2000 4000 6000"
  OMPL_QUERIES=2; OMPL_LIMIT=1; CAP_MS=60000
fi
if [ -n "$PAIRS" ]; then
  for s in $SIZES; do FAR[$s]=$PAIRS; done
  DENSITY_PAIRS=$PAIRS
fi
if [ -n "$PER_MAP" ]; then COST_PER_MAP=$PER_MAP; INT_PER_MAP=$PER_MAP; fi

queries() {  # queries LABEL MAP CSV ARGS...
  local label="$1" map="$2" csv="$3"; shift 3
  "$BIN/paper_bench" queries --map "$map" --label "$label" --csv "$csv" --cap-ms "$CAP_MS" "$@"
}

# 1. Runtime vs map size, far-apart pairs on random maps at 40 %.
if wants size; then
  for s in $SIZES; do
    m="$(genmap "$s" 40)"
    step "1 size: random$s-40-0, ${FAR[$s]} far pairs"
    queries "random$s-40-0" "$m" "$OUT/size_$s.csv" --far "${FAR[$s]}"
  done
fi

# 2. Runtime vs density at 512: the shared 10-40 % maps and a generated 50 % map; pairs inside
#    the largest component (at 50 % far pairs are seldom connected).
if wants density; then
  for d in 10 20 30 40; do
    for m in $(ls "$MAPS"/random/random512-$d-*.map | sort | head -n "$DENSITY_MAPS"); do
      n="$(basename "$m" .map)"
      step "2 density: $n, $DENSITY_PAIRS pairs"
      queries "$n" "$m" "$OUT/density_$n.csv" --component "$DENSITY_PAIRS"
    done
  done
  m="$(genmap 512 50)"
  step "2 density: random512-50-0, $((DENSITY_PAIRS * DENSITY_MAPS)) pairs"
  queries "random512-50-0" "$m" "$OUT/density_random512-50-0.csv" --component "$((DENSITY_PAIRS * DENSITY_MAPS))"
fi

# Map classes of the shared folder for experiments 3 and 4: CLASS:GLOB (the first maps of each).
CLASSES=("street:street/512/*.map" "random:random/random512-*-0.map" "room:room/*.map"
         "maze:maze/*.map" "bg512:bg512/*.map")

# 3. Path cost over ANYA's optimum, scenario queries spread over each map.
if wants cost; then
  for c in "${CLASSES[@]}"; do
    cls="${c%%:*}"
    for m in $(ls $MAPS/${c#*:} | sort); do
      n="$(basename "$m" .map)"
      step "3 cost: $cls/$n, $COST_PER_MAP queries"
      queries "$cls/$n" "$m" "$OUT/cost_$n.csv" --scen "$COST_PER_MAP"
    done
  done
fi

# 4. HVG's internals per class (A*'s path, 1 and 2 threads), plus the generated 2000 and 6000 maps.
if wants internals; then
  for c in "${CLASSES[@]}"; do
    cls="${c%%:*}"
    for m in $(ls $MAPS/${c#*:} | sort | head -n 6); do
      n="$(basename "$m" .map)"
      step "4 internals: $cls/$n"
      "$BIN/paper_bench" internals --map "$m" --label "$cls/$n" --csv "$OUT/internals_$n.csv" --scen "$INT_PER_MAP"
    done
  done
  for s in $( [ $QUICK = 1 ] && echo 2000 || echo 2000 6000 ); do
    m="$(genmap "$s" 40)"
    step "4 internals: random$s-40-0"
    "$BIN/paper_bench" internals --map "$m" --label "random$s/random$s-40-0" \
      --csv "$OUT/internals_random$s-40-0.csv" --far "$INT_PER_MAP"
  done
fi

# 5. Peak resident memory: one process per method and map, measured by GNU time from outside,
#    on the first pair experiment 1 solved on that map (the first far pair if it did not run).
if wants memory; then
  MEM="$OUT/memory.csv"
  echo "map,method,max_rss_kb,elapsed_s,found,length" > "$MEM"
  for s in $MEM_SIZES; do
    m="$(genmap "$s" 40)"
    pair=()
    if [ -f "$OUT/size_$s.csv" ]; then
      IFS=, read -r start goal < <(awk -F, '!/^#/ && $4 == "0" { print $5 "," $6; exit }' "$OUT/size_$s.csv")
      pair=(--start "$start" --goal "$goal")
    fi
    while IFS= read -r method; do
      step "5 memory: random$s-40-0, $method"
      out="$( /usr/bin/time -v "$BIN/paper_bench" memory --map "$m" --label "random$s-40-0" \
              --method "$method" "${pair[@]}" 2> "$OUT/time.log" )"
      rss="$(awk -F': ' '/Maximum resident set size/ { print $2 }' "$OUT/time.log")"
      el="$(awk -F': ' '/Elapsed \(wall clock\)/ { print $2 }' "$OUT/time.log")"
      found="$(echo "$out" | cut -d, -f3)"; len="$(echo "$out" | cut -d, -f4)"
      echo "random$s-40-0,$method,$rss,$el,${found:-1},${len:-}" >> "$MEM"
    done < <(echo none; "$BIN/paper_bench" methods)
  done
  rm -f "$OUT/time.log"
fi

# 6. OMPL: simplifiers on RRTConnect, RRT* and PRM paths on the street maps.
if wants ompl; then
  step "6 ompl: street/512, $OMPL_QUERIES queries a map, planners rrtconnect,rrtstar,prm (${OMPL_LIMIT} s)"
  "$BIN/simplify_bench" "$OMPL_QUERIES" "$OMPL_LIMIT" "$MAPS" "$OUT/ompl.csv" rrtconnect,rrtstar,prm \
    | tee "$OUT/ompl.txt"
fi

# 7. Batches: planMany with 1, 2, 4, ... workers on Berlin_0_512's whole scenario.
if wants batch; then
  step "7 batch: Berlin_0_512, jobs 1 to $(nproc)"
  "$BIN/batch_bench" --map "$MAPS/street/512/Berlin_0_512.map" --csv "$OUT/batch.csv" \
    $( [ $QUICK = 1 ] && echo --reps 1 --limit 600 || echo --reps 3 ) | tee "$OUT/batch.txt"
fi

if [ $PLOTS = 1 ]; then
  step "plots into $IMAGES, summary $OUT/summary.md"
  PY=/usr/bin/python3  # Debian's, which has python3-matplotlib (not a pyenv or venv python)
  [ -x "$PY" ] || PY=python3
  "$PY" "$ROOT/scripts/plot_bench.py" --results "$OUT" --images "$IMAGES" --summary "$OUT/summary.md"
  cp "$OUT/summary.md" "$IMAGES/summary.md"
  if [ $UPDATE_DOCS = 1 ]; then
    "$PY" "$ROOT/scripts/plot_bench.py" --results "$OUT" --doc "$ROOT/docs/benchmarks.md"
    step "docs/benchmarks.md: tables rewritten from $OUT; update its prose and header to this run"
  fi
  if [ -f "$OUT/batch.csv" ]; then  # experiment 7: its plot and table (docs/benchmarks.md, "Batches")
    "$PY" "$ROOT/scripts/plot_batch.py" --csv "$OUT/batch.csv" --image "$IMAGES/batch_scaling.png" \
      --table "$IMAGES/batch.md"
  fi
fi
step "done in $(((SECONDS - T0) / 60)) min $(((SECONDS - T0) % 60)) s"
