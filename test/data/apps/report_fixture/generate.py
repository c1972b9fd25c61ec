#!/usr/bin/env python3
"""Writes run/: a small `foon_exec --recipe bloody_mary --out DIR` output for
test/apps/html_report_test.cpp (layout: apps/foon_exec/run_output.hpp).

Three trials of a bullet run:
  seed 7  success: 3 macro steps, every scene file, trajectory.csv and poses.csv
  seed 8  failure at step 2 (the bottle is knocked over): 2 of 3 planned steps,
          no scene_2_after.json
  seed 9  failure in macro planning: trial.json only
The arm's link origins come from a rough planar model of the iiwa (not its
real kinematics): enough to draw line segments that move with the joints.
Run from this folder: python3 generate.py (deterministic output).
"""
import json
import math
import os
import shutil

HERE = os.path.dirname(os.path.abspath(__file__))
RUN = os.path.join(HERE, "run")
BASE = (-0.495, 0.0, 0.75)
TABLE = {"position_m": [0.0, 0.0, 0.73], "orientation_wxyz": [1.0, 0.0, 0.0, 0.0], "size_m": [0.29, 1.35, 0.04]}

OBJECTS = {  # name: (shape, size_m, position_m at the start)
    "drinking_glass": ("cylinder", [0.074, 0.074, 0.115], [0.0, -0.06, 0.8075]),
    "bottle_vodka": ("cylinder", [0.07, 0.07, 0.28], [0.07, -0.32, 0.89]),
    "cup_ice": ("cylinder", [0.08, 0.08, 0.09], [-0.07, 0.19, 0.795]),
    "knife": ("box", [0.22, 0.03, 0.02], [-0.06, 0.45, 0.76]),
}
UPRIGHT = [1.0, 0.0, 0.0, 0.0]
TIPPED = [math.cos(math.pi / 4), math.sin(math.pi / 4), 0.0, 0.0]  # 90 degrees about x: lying on its side


def r(x, digits=4):
    return round(x, digits)


def joints_at(t):
    return [r(0.4 * math.sin(0.5 * t)), r(0.6 + 0.3 * math.sin(0.8 * t)), r(0.1 * math.cos(t)),
            r(-1.2 + 0.25 * math.sin(0.6 * t)), r(0.05 * t), r(0.9 + 0.2 * math.cos(0.7 * t)), r(0.3 * math.sin(t))]


def links_at(q):
    """Link origins of a rough planar arm: yaw a1, shoulder a2, elbow a4, wrist a6."""
    yaw, shoulder, elbow, wrist = q[0], q[1], q[3], q[5]
    out = [("link_0", BASE)]
    s = (BASE[0], BASE[1], BASE[2] + 0.34)
    out.append(("link_1", (BASE[0], BASE[1], BASE[2] + 0.15)))
    out.append(("link_2", s))

    def along(p, pitch, length):
        d = (math.sin(pitch) * math.cos(yaw), math.sin(pitch) * math.sin(yaw), math.cos(pitch))
        return (p[0] + length * d[0], p[1] + length * d[1], p[2] + length * d[2])

    e = along(s, shoulder, 0.4)
    out.append(("link_3", along(s, shoulder, 0.2)))
    out.append(("link_4", e))
    w = along(e, shoulder - elbow, 0.4)
    out.append(("link_5", along(e, shoulder - elbow, 0.2)))
    out.append(("link_6", w))
    h = along(w, shoulder - elbow + wrist, 0.126)
    out.append(("link_7", along(w, shoulder - elbow + wrist, 0.06)))
    out.append(("gripper_base", h))
    side = (-math.sin(yaw) * 0.04, math.cos(yaw) * 0.04, 0.0)
    tip = along(h, shoulder - elbow + wrist, 0.06)
    out.append(("left_finger", (tip[0] + side[0], tip[1] + side[1], tip[2])))
    out.append(("right_finger", (tip[0] - side[0], tip[1] - side[1], tip[2])))
    return [(n, [r(c) for c in p]) for n, p in out]


def object_pose(seed, name, t):
    """Positions over time: seed 7 carries the bottle over the glass in step 2 and
    back; seed 8 knocks the bottle over at t = 3.5 s."""
    shape, size, start = OBJECTS[name]
    pos, quat = list(start), UPRIGHT
    if name == "bottle_vodka" and seed == 7 and 2.0 <= t:
        k = min(1.0, (t - 2.0) / 1.5) if t < 4.0 else max(0.0, 1.0 - (t - 4.0) / 1.5)
        pos = [start[0] - 0.07 * k, start[1] + 0.2 * k, start[2] + 0.12 * k]
    if name == "bottle_vodka" and seed == 8 and t >= 3.5:
        pos, quat = [start[0] + 0.05, start[1], 0.785], TIPPED
    return [r(c) for c in pos], quat


def scene(seed, t):
    objects = []
    for name, (shape, size, _) in OBJECTS.items():
        pos, quat = object_pose(seed, name, t)
        objects.append({"name": name, "shape": shape, "size_m": size, "position_m": pos,
                        "orientation_wxyz": quat, "upright": quat == UPRIGHT})
    q = joints_at(t)
    return {"t_s": r(t, 3), "table": TABLE, "objects": objects,
            "robot": {"joints_rad": q, "links": [{"name": n, "position_m": p, "orientation_wxyz": UPRIGHT}
                                                 for n, p in links_at(q)]}}


MACRO_PLAN = ["(pour_vodka_0)", "(pour_ice_1)", "(stir_2)"]
MICRO = {
    "(pour_vodka_0)": ["(pick-from-cell bottle_vodka cell_1_2)", "(pour bottle_vodka drinking_glass vodka)",
                       "(place-small bottle_vodka cell_1_2)"],
    "(pour_ice_1)": ["(pick-from-cell cup_ice cell_0_1)", "(pour cup_ice drinking_glass ice)",
                     "(place-small cup_ice cell_0_1)"],
    "(stir_2)": ["(pick-from-cell spoon cell_0_5)", "(stir spoon drinking_glass)", "(place-small spoon cell_0_5)"],
}
ATOMS_BEFORE = {
    "(pour_vodka_0)": ["(in bottle_vodka vodka)", "(on cell_0_3 drinking_glass)", "(on cell_1_2 bottle_vodka)"],
    "(pour_ice_1)": ["(in drinking_glass vodka)", "(in cup_ice ice)", "(on cell_0_1 cup_ice)"],
    "(stir_2)": ["(in drinking_glass vodka)", "(in drinking_glass ice)", "(on cell_0_5 spoon)"],
}
ATOMS_AFTER = {
    "(pour_vodka_0)": ["(in drinking_glass vodka)", "(on cell_0_3 drinking_glass)", "(on cell_1_2 bottle_vodka)"],
    "(pour_ice_1)": ["(in drinking_glass vodka)", "(in drinking_glass ice)", "(on cell_0_1 cup_ice)"],
    "(stir_2)": ["(in drinking_glass vodka)", "(in drinking_glass ice)", "(mixed drinking_glass)",
                 "(on cell_0_5 spoon)"],
}
STEP_TIMES = [(0.0, 2.0), (2.0, 4.0), (4.0, 6.0)]


def write(path, text):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as f:
        f.write(text)


def write_json(path, value):
    write(path, json.dumps(value, indent=1) + "\n")


def bullet_trial(seed, steps_done, failure):
    d = os.path.join(RUN, "trial_%d" % seed)
    end = STEP_TIMES[steps_done - 1][1] if failure is None else 3.6
    steps = []
    for k in range(1, steps_done + 1):
        action = MACRO_PLAN[k - 1]
        start, stop = STEP_TIMES[k - 1]
        failed = failure is not None and k == steps_done
        stop = end if failed else stop
        steps.append({"index": k, "macro_action": action.strip("()"), "micro_plan": MICRO[action] if not failed else MICRO[action][:2],
                      "planning_s": r(0.05 + 0.03 * k + 0.01 * seed, 3), "sim_s_start": start, "sim_s_end": stop,
                      "success": not failed, "reason": "object knocked off: bottle_vodka lies on its side" if failed else None})
        name = "step_%d_%s" % (k, action.strip("()"))
        write(os.path.join(d, name + ".pddl"), "(define (problem step_%d) (:domain micro))\n" % k)
        write(os.path.join(d, name + ".plan"), "\n".join(MICRO[action]) + "\n")
        write(os.path.join(d, name + ".before.txt"), "\n".join(ATOMS_BEFORE[action]) + "\n")
        if not failed:
            write(os.path.join(d, name + ".after.txt"), "\n".join(ATOMS_AFTER[action]) + "\n")
        write_json(os.path.join(d, "scene_%d_before.json" % k), scene(seed, start))
        if not failed:
            write_json(os.path.join(d, "scene_%d_after.json" % k), scene(seed, stop))
    write_json(os.path.join(d, "trial.json"), {
        "seed": seed, "recipe": "bloody_mary", "mode": "bullet", "success": failure is None, "failure": failure,
        "macro_plan": MACRO_PLAN, "macro_planning_s": 0.412, "steps": steps, "left_out": [],
        "repairs": [] if failure is None else [{"level": "micro", "step": steps_done, "cause": "grasp missed",
                                                "replanned": True, "detail": "cup_ice slipped; picked again"}]})
    write(os.path.join(d, "macro_plan.txt"), "\n".join(MACRO_PLAN) + "\n")
    rows = ["t_s,step,x_m,y_m,z_m,qw,qx,qy,qz,a1_rad,a2_rad,a3_rad,a4_rad,a5_rad,a6_rad,a7_rad,gripper_m"]
    n = int(round(end * 50))
    for i in range(n + 1):
        t = i / 50.0
        q = joints_at(t)
        step = next(k for k, (a, b) in enumerate(STEP_TIMES, 1) if t <= b or k == len(STEP_TIMES))
        tcp = links_at(q)[-3][1]
        rows.append(",".join(str(v) for v in [r(t, 3), step] + tcp + [1, 0, 0, 0] + q + [0.04]))
    write(os.path.join(d, "trajectory.csv"), "\n".join(rows) + "\n")
    rows = ["t_s,body,x_m,y_m,z_m,qw,qx,qy,qz"]
    for i in range(int(round(end * 10)) + 1):
        t = i / 10.0
        for name in OBJECTS:
            pos, quat = object_pose(seed, name, t)
            rows.append(",".join(str(v) for v in [r(t, 3), name] + pos + quat))
        for name, p in links_at(joints_at(t)):
            rows.append(",".join(str(v) for v in [r(t, 3), name] + p + UPRIGHT))
    write(os.path.join(d, "poses.csv"), "\n".join(rows) + "\n")
    return {"seed": seed, "success": failure is None, "macro_length": 3, "micro_length": sum(len(s["micro_plan"]) for s in steps),
            "planning_s": r(0.412 + sum(s["planning_s"] for s in steps), 3), "wall_s": 9.5, "failure": failure,
            "failed_step": None if failure is None else steps_done,
            "failed_macro_action": None if failure is None else MACRO_PLAN[steps_done - 1],
            "failure_reason": None if failure is None else steps[-1]["reason"], "left_out": [],
            "demonstrations": 1, "exact_matches": 5, "generalized_matches": 0, "sim_s": end}


def main():
    shutil.rmtree(RUN, ignore_errors=True)
    t7 = bullet_trial(7, 3, None)
    t8 = bullet_trial(8, 2, "macro step 2 (pour_ice_1): object knocked off: bottle_vodka lies on its side")
    failure9 = "macro planning: no plan found"
    write_json(os.path.join(RUN, "trial_9", "trial.json"), {
        "seed": 9, "recipe": "bloody_mary", "mode": "bullet", "success": False, "failure": failure9,
        "macro_plan": [], "macro_planning_s": 0.2, "steps": [], "left_out": [], "repairs": []})
    t9 = {"seed": 9, "success": False, "macro_length": 0, "micro_length": 0, "planning_s": 0.2, "wall_s": 0.3,
          "failure": failure9, "failed_step": None, "failed_macro_action": None, "failure_reason": "no plan found",
          "left_out": [], "demonstrations": 0, "exact_matches": 0, "generalized_matches": 0, "sim_s": 0.0}
    trials = [t7, t8, t9]
    write_json(os.path.join(RUN, "results.json"), {
        "recipe": "bloody_mary", "mode": "bullet", "partial": False, "seed": 7, "trials_requested": 3,
        "trials": trials, "success_rate": 1 / 3,
        "summary": {"execution": "whole, bullet", "trials": 3, "successes": 1, "success_percent": 100 / 3,
                    "micro_length_mean": 9.0, "micro_length_std": 0.0, "planning_s_mean": 0.5,
                    "sim_s_mean": sum(t["sim_s"] for t in trials) / 3, "wall_s_mean": sum(t["wall_s"] for t in trials) / 3,
                    "demonstrations_mean": 2 / 3}})


if __name__ == "__main__":
    main()
