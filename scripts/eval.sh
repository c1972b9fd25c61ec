#!/usr/bin/env bash
# The paper's four rows (Bloody Mary and Greek salad, whole and partial) over
# one block of seeds in Bullet, as a user runs them, optionally side by side
# with a baseline foon_exec in the same run.
#
#   scripts/eval.sh [--bin FOON_EXEC] [--baseline FOON_EXEC] [--seed S] [--trials N]
#                   [--jobs J] [--rows LIST] [--out DIR] [--layout-variations]
#                   [-- FOON_EXEC_ARGS...]
#
#   --bin       the foon_exec under test (default: build/bin/foon_exec)
#   --baseline  another foon_exec run on the same rows and seeds; each row is
#               run by both, one after the other, so that both see the same
#               machine load
#   --seed      first seed of the block (default 100000); trials use S, S+1, ...
#   --trials    trials per row (default 200)
#   --jobs      worker processes per run (default 2)
#   --rows      comma-separated rows (default: all four):
#               bloody_mary,bloody_mary-partial,greek_salad,greek_salad-partial
#   --out       where the reports go (default: eval_<seed>_<trials>)
#   --layout-variations
#               run every row with foon_exec --layout-variations (the robot
#               base moved and turned, the table mirrored, extra obstacles:
#               docs/scenes.md); off by default, the scenes as written
#   after --    more foon_exec arguments for every run (e.g. --tuning FILE)
#
# Writes DIR/<label>-<row>.json (foon_exec --json; label "test" or
# "baseline"), DIR/table.md (success, knocked objects, simulated and wall
# time per row, both binaries), DIR/failures.md (every failed trial: seed,
# step, reason) and DIR/differences.md (the trials whose outcome differs).
# Exit 0 when every run finished (whatever its success rate), 2 on bad
# arguments, 3 when a run could not be made.
set -euo pipefail

root=$(cd "$(dirname "$0")/.." && pwd)
bin="$root/build/bin/foon_exec"
baseline=""
seed=100000
trials=200
jobs=2
rows="bloody_mary,bloody_mary-partial,greek_salad,greek_salad-partial"
out=""
layout=()
extra=()

usage() { sed -n '2,31p' "$0" | sed 's/^# \{0,1\}//'; }
bad() { echo "eval.sh: $1" >&2; usage >&2; exit 2; }

while (($#)); do
  case "$1" in
    --bin) bin=${2:?}; shift 2 ;;
    --baseline) baseline=${2:?}; shift 2 ;;
    --seed) seed=${2:?}; shift 2 ;;
    --trials) trials=${2:?}; shift 2 ;;
    --jobs) jobs=${2:?}; shift 2 ;;
    --rows) rows=${2:?}; shift 2 ;;
    --out) out=${2:?}; shift 2 ;;
    --layout-variations) layout=(--layout-variations); shift ;;
    -h|--help) usage; exit 0 ;;
    --) shift; extra=("$@"); break ;;
    *) bad "unknown argument '$1'" ;;
  esac
done

[[ "$seed" =~ ^[0-9]+$ ]] || bad "--seed: expected a non-negative integer, got '$seed'"
[[ "$trials" =~ ^[1-9][0-9]*$ ]] || bad "--trials: expected a positive integer, got '$trials'"
[[ "$jobs" =~ ^[1-9][0-9]*$ ]] || bad "--jobs: expected a positive integer, got '$jobs'"
[[ -x "$bin" ]] || bad "--bin: '$bin' is not an executable (build first: scripts/setup.sh)"
[[ -z "$baseline" || -x "$baseline" ]] || bad "--baseline: '$baseline' is not an executable"
IFS=',' read -r -a row_list <<< "$rows"
for r in "${row_list[@]}"; do
  case "$r" in
    bloody_mary|bloody_mary-partial|greek_salad|greek_salad-partial) ;;
    *) bad "--rows: unknown row '$r' (bloody_mary, bloody_mary-partial, greek_salad, greek_salad-partial)" ;;
  esac
done
out=${out:-eval_${seed}_${trials}}
mkdir -p "$out"

labels=(test)
[[ -n "$baseline" ]] && labels+=(baseline)

run_row() {  # label binary row
  local label=$1 exe=$2 row=$3 recipe=${3%-partial} partial=()
  [[ "$row" == *-partial ]] && partial=(--partial)
  local json="$out/$label-$row.json" start
  start=$(date +%s)
  echo "eval.sh: $label $row: $trials trials from seed $seed ($exe)" >&2
  local rc=0
  "$exe" --recipe "$recipe" "${partial[@]}" --trials "$trials" --seed "$seed" --jobs "$jobs" \
    --quiet --json "$json" "${layout[@]}" "${extra[@]}" > "$out/$label-$row.out" 2> "$out/$label-$row.err" || rc=$?
  if ((rc != 0 && rc != 1)); then
    echo "eval.sh: $label $row: foon_exec exited $rc (see $out/$label-$row.err)" >&2
    exit 3
  fi
  echo "$label $row $(( $(date +%s) - start ))" >> "$out/wall.txt"
}

: > "$out/wall.txt"
for r in "${row_list[@]}"; do
  run_row test "$bin" "$r"
  [[ -n "$baseline" ]] && run_row baseline "$baseline" "$r"
done

EVAL_ARGS="${layout[*]} ${extra[*]}" python3 - "$out" "$seed" "$trials" "$rows" "${labels[@]}" <<'PY'
import json, os, sys
out, seed, trials, rows = sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), sys.argv[4].split(",")
labels = sys.argv[5:]
walls = {}
for line in open(os.path.join(out, "wall.txt")):
    label, row, seconds = line.split()
    walls[(label, row)] = int(seconds)
data = {(l, r): json.load(open(os.path.join(out, f"{l}-{r}.json"))) for l in labels for r in rows}

def trials_of(d):
    return {t["seed"]: t for t in d["trials"]}

with open(os.path.join(out, "table.md"), "w") as f:
    f.write(f"Seeds {seed}-{seed + trials - 1}, {trials} trials per row.\n\n")
    if os.environ["EVAL_ARGS"].strip():
        f.write(f"foon_exec arguments for every run: `{os.environ['EVAL_ARGS'].strip()}`\n\n")
    f.write("| row | binary | success | % | knocked / 100 trials | simulated s / trial | wall s (run) |\n")
    f.write("|---|---|---|---|---|---|---|\n")
    for r in rows:
        for l in labels:
            s = data[(l, r)]["summary"]
            f.write(f"| {r} | {l} | {s['successes']}/{s['trials']} | {s['success_percent']:.1f} | "
                    f"{s['knocked_per_100_trials']:.1f} | {s['sim_s_mean']:.1f} | {walls[(l, r)]} |\n")
with open(os.path.join(out, "failures.md"), "w") as f:
    for l in labels:
        for r in rows:
            failed = [t for t in data[(l, r)]["trials"] if not t["success"]]
            f.write(f"## {l} {r}: {len(failed)} failed\n\n")
            for t in failed:
                f.write(f"- seed {t['seed']}, step {t.get('failed_step')}: {t.get('failure')}\n")
            f.write("\n")
if "baseline" in labels:
    with open(os.path.join(out, "differences.md"), "w") as f:
        for r in rows:
            a, b = trials_of(data[("test", r)]), trials_of(data[("baseline", r)])
            diff = [s for s in sorted(a) if s in b and a[s]["success"] != b[s]["success"]]
            f.write(f"## {r}: {len(diff)} trials differ in outcome\n\n")
            for s in diff:
                f.write(f"- seed {s}: test {'succeeds' if a[s]['success'] else 'fails'}, "
                        f"baseline {'succeeds' if b[s]['success'] else 'fails'}\n")
            f.write("\n")
print(open(os.path.join(out, "table.md")).read())
PY
