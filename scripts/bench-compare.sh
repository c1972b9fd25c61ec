#!/usr/bin/env bash
# Compares two figure files of scripts/bench.sh (BUILD_DIR/bench-results/figures.json):
#
#   scripts/bench-compare.sh A.json B.json
#
# Prints one line per figure present in both: name, A, B, unit and the ratio
# B/A (below 1: B is smaller: faster, for times), then the figures found in one
# file only. Exit: 0 printed, 2 a file missing or not a figures file (named).
set -euo pipefail
if (($# != 2)); then
  echo "usage: scripts/bench-compare.sh A.json B.json" >&2
  exit 2
fi
exec python3 - "$1" "$2" <<'PY'
import json
import sys


def load(path):
    try:
        with open(path) as f:
            figures = json.load(f)
        return {f["name"]: f for f in figures}, figures
    except (OSError, ValueError, KeyError, TypeError) as error:
        print(f"bench-compare: {path}: not a figures file of scripts/bench.sh: {error}", file=sys.stderr)
        sys.exit(2)


(a, a_list), (b, _) = load(sys.argv[1]), load(sys.argv[2])
first = lambda figures: next(iter(figures.values()), {})
print(f"A: {sys.argv[1]} (commit {first(a).get('commit', '?')}, {first(a).get('machine', '?')})")
print(f"B: {sys.argv[2]} (commit {first(b).get('commit', '?')}, {first(b).get('machine', '?')})")
width = max((len(n) for n in a if n in b), default=10)
print(f"{'figure':<{width}}  {'A':>12}  {'B':>12}  unit   B/A")
for entry in a_list:
    name = entry["name"]
    if name not in b:
        continue
    va, vb = float(entry["value"]), float(b[name]["value"])
    ratio = f"{vb / va:.3f}" if va != 0 else "-"
    print(f"{name:<{width}}  {va:>12.5g}  {vb:>12.5g}  {entry.get('unit', ''):<5}  {ratio}")
only_a = [n for n in a if n not in b]
only_b = [n for n in b if n not in a]
if only_a:
    print("only in A: " + ", ".join(only_a))
if only_b:
    print("only in B: " + ", ".join(only_b))
PY
