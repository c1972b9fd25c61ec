// foon_exec's HTML report of a run: one self-contained page written from the
// run's output directory (the layout of `foon_exec ... --out DIR`, see
// run_output.hpp). The page loads nothing: CSS, JavaScript, SVG figures and
// PNG snapshots (data: URIs) are inline, so it opens from disk or as a mail
// attachment. Its parts, by element id:
//   success-table        the summary of results.json and one row per trial
//                        (seed, success, macro/micro length, times, knocked
//                        objects when the run counted them, failure); the
//                        caption gives knocked objects per 100 trials
//                        (#knocked-summary)
//   foon-graph           the recipe's FOON as SVG (#foon-graph-svg) from the
//                        recipe file the run recorded (results.json
//                        "recipe_file", else a trial.json's), else from
//                        data/recipes/<recipe>.txt (found from FOON_DATA_ROOT or
//                        the ancestors of the executable, the working directory
//                        and DIR), or a note saying it was not found
//   macro-plan           per trial (macro-plan-<seed>): its knocked objects
//                        (#knocked-<seed>), failure and repairs, each macro step
//                        (#step-<seed>-<k>) with its micro plan, planning and
//                        simulated time, result or failure reason, the perceived
//                        atoms it changed (step_<k>_*.before/.after.txt) and the
//                        objects it knocked (a step's "knocked" names in
//                        trial.json, else the objects that moved more than 2 cm
//                        between scene_<k>_before/after.json though none of its
//                        micro actions names them; "-" without both scenes);
//                        planned steps that were not reached are listed too
//   planning-time-plot   per trial, an SVG bar chart of planning time per step
//   joint-plot           per trial, the 7 joint angles vs time (trajectory.csv)
//   snapshots            per trial (at most the first 3 with scene files), one
//                        <img class="snapshot" data-step="K" data-side="before|after">
//                        per scene_<K>_<side>.json, drawn by scene_snapshot.hpp
//   replay               a <canvas id="replay-canvas"> playing poses.csv with
//                        play/pause (#replay-play), a time slider (#replay-slider),
//                        the time and step (#replay-time) and, with several
//                        trials, a trial menu (#replay-trial); poses are thinned
//                        so all replays together hold at most ~60000 body poses.
//                        Each frame is the snapshots' drawing (draw_scene) of the
//                        posed scene, as groups of primitives stored once each
//                        (report/report.js paints them). Its script sets
//                        <html data-replay="ready"> (or "none").
// The page around the sections, its CSS and its script are the files
// report/report.html.in, report.css and report.js, embedded at build time.
// A symbolic run has no trajectory, poses or scenes, a failed trial stops
// early: the sections say what is missing. The page is written atomically
// (temporary file in DIR, then rename) to DIR/report.html.
//
// Errors (nothing is written): foon::IoError when DIR, results.json or the
// trial.json of an existing trial_<seed>/ cannot be read (a trial without a
// folder gets a note) or the page cannot be written; foon::ParseError
// (FILE:LINE:COLUMN) for malformed JSON or CSV; foon::InputError naming the
// file for a missing or mistyped field. The caller maps them to its exit codes
// (2 for bad input, 3 for I/O).
#pragma once

#include <filesystem>

namespace foon_exec {

/// Writes out_dir/report.html (see above).
void write_html_report(const std::filesystem::path& out_dir);

}  // namespace foon_exec
