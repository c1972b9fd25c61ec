#!/usr/bin/env bash
# Builds libfoon's benchmarks (bench/*_bench.cpp) in Release and runs them all,
# then prints every figure with a one-line label (bench/summarize_bench.py).
#
#   scripts/bench.sh [--build-dir DIR] [--only NAME[,NAME...]] [--out DIR]
#
#   --build-dir DIR  build tree (default: $FOON_BENCH_BUILD_DIR, else build/);
#                    configured with CMAKE_BUILD_TYPE=Release
#   --only NAMES     run only these benchmarks, by the NAME of bench/NAME_bench.cpp
#                    (e.g. --only ik,dmp); default all
#   --out DIR        where the raw results go (default: BUILD_DIR/bench-results):
#                    NAME.json (Google Benchmark JSON), NAME.log (console output),
#                    hierarchical_vs_classical_RECIPE.csv and .log,
#                    planning_time_RECIPE.svg, summary.txt, and figures.json (every
#                    figure as {name, value, unit, machine, commit}, for
#                    scripts/bench-compare.sh) (these files are replaced)
#
# Environment: FOON_DATASET_DIR (the public FOON dataset for the load + merge
# figures; default ../shared/foon-dataset next to the repository when present),
# FOON_BENCH_SCENES (scenes of the planning-time curve, default 10),
# FOON_BENCH_TIMEOUT (its per-call limit in s, default 10), FOON_BENCH_TRIALS
# (whole Bullet trials as RECIPE:SEED, default "greek_salad:1 bloody_mary:1"),
# FOON_BENCH_CPU (run the benchmarks under `taskset -c CPU`), FOON_JOBS (build
# jobs, default nproc).
# Needs what scripts/setup.sh installs (Debian packages, Fast Downward); a
# benchmark that cannot plan reports its error in the summary.
# Not part of ctest: with the defaults it takes about 15-25 minutes on a
# 2-core machine (the planning-time curve over 10 scenes is most of it).
# Exit: 0 all benchmarks ran, 1 one failed (named), 2 bad arguments.
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${FOON_BENCH_BUILD_DIR:-$root/build}"
out_dir=""
only=""
usage="usage: scripts/bench.sh [--build-dir DIR] [--only NAME[,NAME...]] [--out DIR]"

while (($#)); do
  case "$1" in
    --build-dir) (($# >= 2)) || { echo "bench.sh: --build-dir wants a directory" >&2; exit 2; }
                 build_dir="$2"; shift 2 ;;
    --only)      (($# >= 2)) || { echo "bench.sh: --only wants benchmark names" >&2; exit 2; }
                 only="$2"; shift 2 ;;
    --out)       (($# >= 2)) || { echo "bench.sh: --out wants a directory" >&2; exit 2; }
                 out_dir="$2"; shift 2 ;;
    -h|--help)   echo "$usage"; exit 0 ;;
    *)           echo "bench.sh: unknown argument '$1'" >&2; echo "$usage" >&2; exit 2 ;;
  esac
done
build_dir="$(realpath -m "$build_dir")"
out_dir="$(realpath -m "${out_dir:-$build_dir/bench-results}")"

all_names=()
for source in "$root"/bench/*_bench.cpp; do
  name="$(basename "$source" _bench.cpp)"
  all_names+=("$name")
done
names=()
if [[ -n "$only" ]]; then
  IFS=',' read -r -a wanted <<<"$only"
  for name in "${wanted[@]}"; do
    [[ -f "$root/bench/${name}_bench.cpp" ]] || {
      echo "bench.sh: no benchmark '$name' (have: ${all_names[*]})" >&2; exit 2; }
    names+=("$name")
  done
else
  names=("${all_names[@]}")
fi

scenes="${FOON_BENCH_SCENES:-10}"
timeout_s="${FOON_BENCH_TIMEOUT:-10}"
trials="${FOON_BENCH_TRIALS:-greek_salad:1 bloody_mary:1}"
if [[ -z "${FOON_DATASET_DIR:-}" && -d "$root/../shared/foon-dataset" ]]; then
  export FOON_DATASET_DIR="$(realpath "$root/../shared/foon-dataset")"
fi
runner=(env)
[[ -n "${FOON_BENCH_CPU:-}" ]] && runner=(taskset -c "$FOON_BENCH_CPU")

# ---- build (Release) ----------------------------------------------------------
targets=()
for name in "${names[@]}"; do targets+=("foon_${name}_bench"); done
configure=(-DCMAKE_BUILD_TYPE=Release -DFOON_BUILD_BENCHMARKS=ON)
[[ -f "$build_dir/CMakeCache.txt" ]] || { command -v ninja >/dev/null && configure+=(-G Ninja); }
echo "bench.sh: configuring $build_dir (Release) and building ${targets[*]}"
cmake -S "$root" -B "$build_dir" "${configure[@]}" >/dev/null
cmake --build "$build_dir" -j "${FOON_JOBS:-$(nproc)}" --target "${targets[@]}"

# ---- run ---------------------------------------------------------------------
mkdir -p "$out_dir"
# Only the files this script writes are replaced.
rm -f "$out_dir/summary.txt" "$out_dir/figures.json"
for name in "${names[@]}"; do
  rm -f "$out_dir/$name.json" "$out_dir/$name.log"
  for recipe in bloody_mary greek_salad; do
    rm -f "$out_dir/${name}_$recipe.csv" "$out_dir/${name}_$recipe.log" "$out_dir/planning_time_$recipe.svg"
  done
done
{
  echo "# $(date -u '+%Y-%m-%d %H:%M UTC') on $(hostname)"
  echo "# $(nproc) CPUs: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2- | sed 's/^ *//')"\
       "at $(grep -m1 'cpu MHz' /proc/cpuinfo | cut -d: -f2 | awk '{printf "%.0f", $1}') MHz,"\
       "$(awk '/MemTotal/ {printf "%.0f GiB", $2 / 1048576}' /proc/meminfo)"
  cache="$build_dir/CMakeCache.txt"
  compiler="$(sed -n 's/^CMAKE_CXX_COMPILER:[A-Z]*=//p' "$cache")"
  echo "# $(. /etc/os-release && echo "$PRETTY_NAME"), $("${compiler:-c++}" --version | head -1),"\
       "build type $(sed -n 's/^CMAKE_BUILD_TYPE:[A-Z]*=//p' "$cache")"
  echo "# load average before the run: $(cut -d' ' -f1-3 /proc/loadavg)"
  echo "# dataset: ${FOON_DATASET_DIR:-not set (dataset figures are skipped)}"
} | tee "$out_dir/summary.txt"

failed=()
results=()  # the files the summary is printed from, in run order
for name in "${names[@]}"; do
  exe="$build_dir/bin/foon_${name}_bench"
  echo "bench.sh: running $name (load average $(cut -d' ' -f1 /proc/loadavg))"
  case "$name" in
    hierarchical_vs_classical)
      for recipe in bloody_mary greek_salad; do
        "${runner[@]}" "$exe" --recipe "$recipe" --scenes "$scenes" --timeout "$timeout_s" \
          --out "$out_dir/hierarchical_vs_classical_$recipe.csv" \
          --svg "$out_dir/planning_time_$recipe.svg" 2>"$out_dir/${name}_$recipe.log" &&
          results+=("$out_dir/${name}_$recipe.csv") || failed+=("$name ($recipe)")
      done ;;
    whole_trial)
      trial_args=()
      for t in $trials; do trial_args+=(--trial "$t"); done
      "${runner[@]}" "$exe" "${trial_args[@]}" --benchmark_out="$out_dir/$name.json" \
        --benchmark_out_format=json >"$out_dir/$name.log" 2>&1 &&
        results+=("$out_dir/$name.json") || failed+=("$name") ;;
    *)
      "${runner[@]}" "$exe" --benchmark_out="$out_dir/$name.json" --benchmark_out_format=json \
        >"$out_dir/$name.log" 2>&1 && results+=("$out_dir/$name.json") || failed+=("$name") ;;
  esac
done
echo "# load average after the run: $(cut -d' ' -f1-3 /proc/loadavg)" >>"$out_dir/summary.txt"

echo
machine="$(hostname), $(nproc) CPUs $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2- | sed 's/^ *//'), $(awk '/MemTotal/ {printf "%.0f GiB", $2 / 1048576}' /proc/meminfo)"
commit="$(git -C "$root" rev-parse --short HEAD 2>/dev/null || echo unknown)"
git -C "$root" diff --quiet HEAD 2>/dev/null || commit="$commit+changes"
((${#results[@]})) && python3 "$root/bench/summarize_bench.py" --json "$out_dir/figures.json" \
  --machine "$machine" --commit "$commit" "${results[@]}" | tee -a "$out_dir/summary.txt"
echo "bench.sh: raw results and logs in $out_dir"
if ((${#failed[@]})); then
  echo "bench.sh: failed: ${failed[*]} (see their .log files)" >&2
  exit 1
fi
