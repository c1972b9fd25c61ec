#!/usr/bin/env python3
"""Prints the figures of a scripts/bench.sh run, one labelled line each.

    bench/summarize_bench.py [--json OUT --machine TEXT --commit SHA] RESULT...

Each RESULT is a file scripts/bench.sh wrote: a Google Benchmark JSON file
(NAME.json, from --benchmark_out) or the aggregated CSV of
foon_hierarchical_vs_classical_bench (hierarchical_vs_classical_RECIPE.csv,
told by its .csv extension). Figures are printed in the order of the files.
Times are printed in the unit the benchmark reports; "wall" is Google
Benchmark's real_time, "CPU" its cpu_time. A benchmark that reported an
error is printed with its message. With --json OUT, every figure is also
written to OUT as a JSON list of objects {"name", "value", "unit", "machine",
"commit"} (one per timing and per counter; scripts/bench-compare.sh compares
two such files). Exit: 0 printed, 2 no file given or a file that cannot be
read or is not valid JSON / CSV (named, with the cause).
"""
import argparse
import csv
import json
import os
import re
import sys
from pathlib import Path

# Every figure seen, as (name, value, unit), for --json.
FIGURES = []

# Google Benchmark's own keys of an entry; the others are user counters.
STANDARD_KEYS = {
    "name", "family_index", "per_family_instance_index", "run_name", "run_type", "repetitions",
    "repetition_index", "threads", "iterations", "real_time", "cpu_time", "time_unit",
    "aggregate_name", "aggregate_unit", "label", "error_occurred", "error_message",
}


def collect_entry(entry):
    name = entry.get("name", "?")
    if entry.get("error_occurred"):
        return
    unit = entry.get("time_unit", "")
    for key, which in (("real_time", "wall"), ("cpu_time", "cpu")):
        if isinstance(entry.get(key), (int, float)):
            FIGURES.append((f"{name}/{which}", float(entry[key]), unit))
    for key, value in entry.items():
        if key not in STANDARD_KEYS and isinstance(value, (int, float)) and not isinstance(value, bool):
            FIGURES.append((f"{name}/{key}", float(value), ""))

# (pattern of the benchmark name, label, how to print it). Printers take the
# benchmark's JSON entry and return the figure text.


def time_of(entry, which="real_time"):
    return f"{entry[which]:.4g} {entry['time_unit']}"


def wall(entry):
    return f"{time_of(entry)} wall, {time_of(entry, 'cpu_time')} CPU"


def counters(*names, fmt="{:.4g}"):
    def show(entry):
        return ", ".join(f"{n} {fmt.format(entry[n])}" for n in names if n in entry)
    return show


def both(first, second):
    return lambda entry: f"{first(entry)}; {second(entry)}"


def trial_figures(e):
    return (f"{e['wall_s']:.1f} s wall ({e['cpu_time']:.1f} s CPU in this process), "
            f"{'succeeded' if e.get('success') == 1 else 'FAILED'}, "
            f"{int(e['completed_steps'])} of {int(e['macro_steps'])} macro steps, "
            f"micro-plan length {int(e['micro_actions'])}, {e['sim_s']:.0f} s simulated "
            f"(x{e['rtf']:.1f} real time), planning {e['planning_s']:.2f} s, "
            f"{int(e['demonstrations'])} demonstrations")


LABELS = [
    (r"BM_ReadDataset$", "FOON dataset: read every file", both(wall, counters("files", "units"))),
    (r"BM_ReadAndMergeDataset$", "FOON dataset: read + universal merge (target < 0.5 s)",
     both(wall, counters("merged_units", "merged_nodes"))),
    (r"BM_TranslateRecipe/(\w+)$", "macro translation, {0}", both(wall, counters("operators"))),
    (r"BM_PlanRecipe/(\w+)(/.*)?$", "macro plan, {0}, astar(lmcut()), default backend, per call",
     both(wall, counters("plan_length"))),
    (r"BM_PlannerCall/(\w+)/(\w+)/.*_median$", "planner call latency, {1} task, --backend {0}, median of 25",
     lambda e: time_of(e)),
    (r"BM_SasSpeedup/(\d+)/.*$", "backend speed-up, {label}: sas vs pddl medians",
     counters("sas_ms", "pddl_ms", "speedup")),
    (r"BM_GroundMicro$", "grounding the 30-object micro task", both(wall, counters("ground_actions"))),
    (r"BM_GroundMacro/(\d+)$", "grounding the macro task of {label}", wall),
    (r"BM_WriteSasMicro$", "writing the micro task's SAS file", wall),
    (r"BM_ParseHundredActionDomain$", "parsing a 100-action domain", wall),
    (r"BM_ValidateLongPlan$", "validating an 80,006-step plan", wall),
    (r"BM_IkWarmStart1kHzStep$", "IK, warm-started 1 kHz step (target <= 50 us median)",
     counters("median_us", "p99_us", "converged_pct", "iterations")),
    (r"BM_ForwardKinematicsAllLinks$", "forward kinematics, all links", wall),
    (r"BM_TipJacobian$", "geometric Jacobian of the tip", wall),
    (r"BM_IkFromHomeRandomTargets/(\d+)$", "IK from home to a random pose, up to {0} restarts",
     both(wall, counters("converged_pct"))),
    (r"BM_CartesianDmpStep1kHz$", "DMP step, CartesianDmp at 1 kHz (30 basis functions)", wall),
    (r"BM_CartesianDmpLearn2s1kHz30Basis$", "DMP learning, CartesianDmp from a 2 s, 1 kHz demonstration", wall),
    (r"BM_RhythmicDmpStep1kHz$", "DMP step, RhythmicDmp at 1 kHz (3-D, 25 basis functions)", wall),
    (r"BM_Settle/(\w+)$", "scene {0}: build + settle in Bullet", both(wall, counters("simulated_s"))),
    (r"BM_Step/(\w+)$", "scene {0}: 1 simulated s of the settled world (no robot)",
     both(wall, counters("wall_s_per_simulated_s"))),
    (r"BM_Perceive/(\w+)$", "scene {0}: one perception", wall),
    (r"BM_SimRtfSceneWorld/solver_iterations:(\d+)/min_objects:(\d+)",
     "real-time factor, arm at 1 kHz in the greek_salad scene, {0} solver iterations, >= {1} objects "
     "(target >= 10 with ~20 objects)",
     both(lambda e: f"{time_of(e, 'cpu_time')} CPU per step", counters("rtf", "objects", "ik_us"))),
    (r"BM_SimRtfBoxWorld/solver_iterations:(\d+)/objects:(\d+)",
     "real-time factor, arm at 1 kHz on a table with {1} boxes, {0} solver iterations",
     both(lambda e: f"{time_of(e, 'cpu_time')} CPU per step", counters("rtf"))),
    (r"BM_WholeTrial/(greek_salad)/seed:(\d+)", "whole Bullet trial, {0}, seed {1} (target <= 15 s wall, unloaded)",
     lambda e: trial_figures(e)),
    (r"BM_WholeTrial/(\w+)/seed:(\d+)", "whole Bullet trial, {0}, seed {1}",
     lambda e: trial_figures(e)),
]


def fail(message):
    print(f"summarize_bench: {message}", file=sys.stderr)
    sys.exit(2)


def print_google_benchmark(path):
    try:
        data = json.loads(path.read_text())
        entries = data["benchmarks"]
    except (OSError, ValueError, KeyError) as error:
        fail(f"{path}: not a Google Benchmark JSON file: {error}")
    for entry in entries:
        name = entry.get("name", "?")
        if entry.get("run_type") == "aggregate" and entry.get("aggregate_name") != "median":
            continue
        collect_entry(entry)
        for pattern, label, show in LABELS:
            match = re.match(pattern, name)
            if not match:
                continue
            text = label.format(*match.groups(), label=entry.get("label", ""))
            if entry.get("error_occurred"):
                print(f"{text}: error: {entry.get('error_message', '')}")
            else:
                print(f"{text}: {show(entry)}")
            break
        else:
            if entry.get("error_occurred"):
                print(f"{name}: error: {entry.get('error_message', '')}")
            elif "real_time" in entry:
                print(f"{name}: {wall(entry)}")


def print_planning_curve(path):
    recipe = path.stem.replace("hierarchical_vs_classical_", "")
    try:
        lines = [line for line in path.read_text().splitlines() if not line.startswith("#")]
        rows = list(csv.DictReader(lines))
        cells = {(int(r["n"]), r["method"], r["heuristic"]): r for r in rows}
    except (OSError, ValueError, KeyError) as error:
        fail(f"{path}: not the aggregated CSV of foon_hierarchical_vs_classical_bench: {error}")
    if not cells:
        fail(f"{path}: no rows")
    largest = max(n for n, _, _ in cells)
    for heuristic in ("lmcut", "ff"):
        foon = cells.get((largest, "foon", heuristic))
        if foon:
            mean = foon["mean_time_s"] or "-"
            if foon["mean_time_s"]:
                FIGURES.append((f"planning_curve/{recipe}/foon/{heuristic}/n:{largest}/mean_time",
                                float(foon["mean_time_s"]), "s"))
            FIGURES.append((f"planning_curve/{recipe}/foon/{heuristic}/n:{largest}/solved_fraction",
                            float(foon["solved_fraction"]), ""))
            print(f"FOON-based planning, {recipe}, whole recipe (n = {largest}), {heuristic}: "
                  f"{mean} s mean, {float(foon['solved_fraction']):.0%} of scenes solved")
        solved_by_all = [n for (n, m, h), r in cells.items()
                         if m == "classical" and h == heuristic and float(r["solved_fraction"]) == 1.0]
        solved_by_any = [n for (n, m, h), r in cells.items()
                         if m == "classical" and h == heuristic and float(r["solved_fraction"]) > 0.0]
        top = max(solved_by_any) if solved_by_any else 0
        top_time = cells[(top, "classical", heuristic)]["mean_time_s"] if top else "-"
        print(f"classical planning, {recipe}, {heuristic}: every scene solved up to n = "
              f"{max(solved_by_all) if solved_by_all else 0}, some up to n = {top} ({top_time} s mean there)")


def main():
    parser = argparse.ArgumentParser(description="Prints the figures of a scripts/bench.sh run.")
    parser.add_argument("--json", help="also write every figure to this JSON file")
    parser.add_argument("--machine", default="", help="machine description stored with each figure")
    parser.add_argument("--commit", default="", help="commit stored with each figure")
    parser.add_argument("results", nargs="*")
    args = parser.parse_args()
    if not args.results:
        fail("usage: summarize_bench.py [--json OUT] RESULT... (Google Benchmark .json, planning-time .csv)")
    for name in args.results:
        path = Path(name)
        if path.suffix == ".csv":
            print_planning_curve(path)
        else:
            print_google_benchmark(path)
    if args.json:
        figures = [{"name": n, "value": v, "unit": u, "machine": args.machine, "commit": args.commit}
                   for n, v, u in FIGURES]
        tmp = args.json + ".tmp"
        try:
            with open(tmp, "w") as out:
                json.dump(figures, out, indent=1)
                out.write("\n")
            os.replace(tmp, args.json)
        except OSError as error:
            fail(f"{args.json}: cannot write: {error}")


if __name__ == "__main__":
    main()
