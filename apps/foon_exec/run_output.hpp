// Reading the output directory of a `foon_exec ... --out DIR` run, for the
// HTML report and the video (html_report.hpp, run_video.hpp):
//
//   DIR/results.json                the --json report (report.hpp)
//   DIR/trial_<seed>/trial.json     the trial: macro plan, steps, timings
//   DIR/trial_<seed>/trajectory.csv joint angles and TCP pose over time (bullet only)
//   DIR/trial_<seed>/poses.csv      pose of every body at 10 Hz (bullet only)
//   DIR/trial_<seed>/scene_<k>_before.json, scene_<k>_after.json  (bullet only)
//
// Errors: foon::IoError when a file cannot be read; foon::ParseError
// "FILE:LINE:COLUMN: ..." for malformed JSON or CSV; foon::InputError
// "FILE: ..." for well-formed JSON that lacks a required field or has one of
// the wrong type. Times are seconds of simulated time, angles radians,
// positions metres in the world frame.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace foon_exec {

/// The whole text of a file. Throws foon::IoError naming it when it cannot be read.
std::string read_text_file(const std::filesystem::path& file);

/// Parses a JSON file. Throws foon::IoError (unreadable) or foon::ParseError
/// with the file, line and column of the syntax error.
nlohmann::json read_json_file(const std::filesystem::path& file);

/// Reads DIR/results.json and checks its shape: "recipe" (string), "mode"
/// (string), "trials" (array of objects with an unsigned "seed" and a boolean
/// "success"), "summary" (object). Throws as above, naming the file.
nlohmann::json read_results_json(const std::filesystem::path& file);

/// Reads a trial.json and checks its shape: "seed" (unsigned) and "success"
/// (bool) are required; "macro_plan" (array of strings) and "steps" (array of
/// objects with an unsigned "index" and a string "macro_action") are checked
/// when present (a trial that failed in macro planning may have neither).
nlohmann::json read_trial_json(const std::filesystem::path& file);

/// One row of trajectory.csv.
struct TrajectorySample {
  double t_s = 0.0;
  int step = 0;                        ///< 1-based macro step
  std::array<double, 7> joints_rad{};  ///< a1..a7
};

/// Reads trajectory.csv (columns found by header name: t_s, step, a1_rad..a7_rad;
/// other columns are ignored). Throws foon::ParseError "FILE:LINE: ..." for a
/// missing column, a short row or a field that is not a number.
std::vector<TrajectorySample> read_trajectory_csv(const std::filesystem::path& file);

/// Pose of one body at one sample time.
struct BodyPose {
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
};

/// poses.csv grouped by sample time: frames[i][b] is body b at times_s[i].
/// A body absent from a sample keeps its pose of the previous sample (its
/// first pose before it first appears).
struct PoseTrack {
  std::vector<std::string> bodies;  ///< in order of first appearance
  std::vector<double> times_s;      ///< increasing
  std::vector<std::vector<BodyPose>> frames;

  /// Index of a body by name, if present.
  std::optional<std::size_t> body_index(const std::string& name) const;
};

/// Reads poses.csv (header t_s,body,x_m,y_m,z_m,qw,qx,qy,qz; rows of one
/// sample are consecutive). Throws foon::ParseError "FILE:LINE: ..." for a
/// malformed row or a time that goes backwards.
PoseTrack read_poses_csv(const std::filesystem::path& file);

/// DIR/trial_<seed>.
std::filesystem::path trial_directory(const std::filesystem::path& out_dir, std::uint64_t seed);

/// trial_<seed>/scene_<k>_<side>.json; side is "before" or "after".
std::filesystem::path scene_file(const std::filesystem::path& trial_dir, std::size_t step,
                                 const std::string& side);

}  // namespace foon_exec
