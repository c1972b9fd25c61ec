#!/usr/bin/env bash
# Whole-recipe planning time (the macro plan and every micro problem, as
# `foon_exec --symbolic` plans and executes a recipe), one binary against
# another in the same run: the two are run one after the other, ROUNDS times,
# so that load on the machine falls on both alike.
#
#   scripts/planning-time.sh [--bin B] [--baseline A] [--recipe R[,R...]]
#                            [--seed S] [--trials N] [--rounds K] [--out FILE.json]
#
# Prints per recipe and binary: the median and mean over all trials of the
# seconds spent in planner calls per trial (JSON `planner_s`), the calls per
# trial and the median seconds per call; with --out also writes them as a
# list of {name, value, unit, machine, commit} (scripts/bench-compare.sh).
# Defaults: B = build/bin/foon_exec, no baseline, both recipes, S = 100000,
# N = 20, K = 3. Exit 0 when it ran, 1 when a trial failed, 2 for bad arguments.
set -euo pipefail

here="$(cd "$(dirname "$0")/.." && pwd)"
bin="$here/build/bin/foon_exec"
baseline=""
recipes="greek_salad,bloody_mary"
seed=100000
trials=20
rounds=3
out=""

usage() { sed -n '2,16p' "$0" | sed 's/^# \{0,1\}//'; }
while [[ $# -gt 0 ]]; do
  case "$1" in
    --bin) bin="$2"; shift 2 ;;
    --baseline) baseline="$2"; shift 2 ;;
    --recipe) recipes="$2"; shift 2 ;;
    --seed) seed="$2"; shift 2 ;;
    --trials) trials="$2"; shift 2 ;;
    --rounds) rounds="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    -h|--help) usage; exit 0 ;;
    *) echo "planning-time: unknown argument '$1'" >&2; usage >&2; exit 2 ;;
  esac
done
for b in "$bin" ${baseline:+"$baseline"}; do
  [[ -x "$b" ]] || { echo "planning-time: '$b' is not an executable foon_exec" >&2; exit 2; }
done
[[ "$trials" =~ ^[1-9][0-9]*$ && "$rounds" =~ ^[1-9][0-9]*$ && "$seed" =~ ^[0-9]+$ ]] ||
  { echo "planning-time: --trials and --rounds must be positive integers, --seed a number" >&2; exit 2; }

# A baseline binary built elsewhere finds the search binary through FOON_DOWNWARD.
if [[ -z "${FOON_DOWNWARD:-}" ]]; then
  dw="$(ls "$here"/third_party/fast-downward/venv/lib/python3*/site-packages/up_fast_downward/downward/builds/release/bin/downward 2>/dev/null | head -1 || true)"
  [[ -n "$dw" ]] && export FOON_DOWNWARD="$dw"
fi

work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
status=0
IFS=',' read -r -a recipe_list <<< "$recipes"
for ((k = 1; k <= rounds; ++k)); do
  for r in "${recipe_list[@]}"; do
    for which in new base; do
      b="$bin"
      if [[ "$which" == base ]]; then
        [[ -n "$baseline" ]] || continue
        b="$baseline"
      fi
      if ! "$b" --symbolic --recipe "$r" --trials "$trials" --seed "$seed" --quiet \
          --json "$work/$r.$which.$k.json" > /dev/null 2> "$work/$r.$which.$k.log"; then
        echo "planning-time: $r with $b failed; the end of its output:" >&2
        tail -n 20 "$work/$r.$which.$k.log" >&2
        status=1
      fi
    done
  done
done

commit="$(git -C "$here" rev-parse --short HEAD 2>/dev/null || echo unknown)"
python3 - "$work" "$out" "$commit" "$bin" "$baseline" "${recipe_list[@]}" <<'EOF'
import glob, json, os, platform, statistics, sys
work, out, commit, new_bin, base_bin = sys.argv[1:6]
recipes = sys.argv[6:]
machine = f"{platform.node()} {os.cpu_count()} cores"
figures = []
print(f"{'recipe':<13} {'binary':<9} {'trials':>6} {'median s':>9} {'mean s':>8} {'calls':>6} {'s/call':>8}")
for r in recipes:
    for which, path in (("new", new_bin), ("baseline", base_bin)):
        if not path:
            continue
        tag = "new" if which == "new" else "base"
        trials = []
        for f in sorted(glob.glob(f"{work}/{r}.{tag}.*.json")):
            trials += json.load(open(f))["trials"]
        if not trials:
            continue
        per_trial = [t["planner_s"] for t in trials]
        calls = [t["planner_calls"] for t in trials]
        per_call = [t["planner_s"] / t["planner_calls"] for t in trials if t["planner_calls"]]
        med, mean = statistics.median(per_trial), statistics.mean(per_trial)
        print(f"{r:<13} {which:<9} {len(trials):>6} {med:>9.4f} {mean:>8.4f} "
              f"{statistics.mean(calls):>6.1f} {statistics.median(per_call):>8.4f}")
        name = f"planning/{r}/{which}"
        figures += [
            {"name": f"{name}/median_s_per_trial", "value": med, "unit": "s", "machine": machine, "commit": commit},
            {"name": f"{name}/mean_s_per_trial", "value": mean, "unit": "s", "machine": machine, "commit": commit},
            {"name": f"{name}/median_s_per_call", "value": statistics.median(per_call), "unit": "s", "machine": machine, "commit": commit},
        ]
if out:
    tmp = out + ".tmp"
    with open(tmp, "w") as f:
        json.dump(figures, f, indent=1)
    os.replace(tmp, out)
EOF
exit "$status"
