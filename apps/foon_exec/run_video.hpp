// A video of one simulated trial of a foon_exec run (the --video option),
// rendered offscreen from trial_<seed>/poses.csv with the snapshots' Cairo
// renderer and camera (scene_snapshot.hpp), object shapes from
// scene_1_before.json, one frame per poses.csv sample (10 Hz) played at that
// rate, captioned with the simulated time and the macro step (trial.json).
// Frames are piped as raw BGRA to `ffmpeg` (found on PATH) and encoded as
// H.264 MP4; the file is written atomically (temporary file, then rename).
//
// Errors (nothing is written): foon::Error "ffmpeg was not found on PATH ..."
// when ffmpeg is not installed (the caller reports it, exit code 3);
// foon::InputError when the trial has no poses.csv or scene_1_before.json
// (a symbolic trial); foon::IoError / foon::ParseError from reading the files;
// foon::Error with ffmpeg's last output lines when ffmpeg fails.
#pragma once

#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

namespace foon_exec {

/// The directory of PATH holding an executable `name`, or "" when there is none.
std::string find_on_path(const std::string& name);

/// A replay or video frame's caption: "seed S  t = T s" and, while a step of
/// `trial` (its trial.json) runs, "  step K (ACTION)".
std::string frame_caption(std::uint64_t seed, double t_s, const nlohmann::json& trial);

/// Writes the video of trial `seed` of the run in `out_dir` to `mp4`.
void write_video(const std::filesystem::path& out_dir, std::uint64_t seed,
                 const std::filesystem::path& mp4);

}  // namespace foon_exec
