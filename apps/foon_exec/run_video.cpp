// The video of a trial: see run_video.hpp.
#include "run_video.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <nlohmann/json.hpp>
#include <vector>

#include "foon/error.hpp"
#include "run_output.hpp"
#include "scene_snapshot.hpp"

extern char** environ;

namespace foon_exec {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

/// A temporary file made with mkstemp, removed on destruction unless released.
class TemporaryFile {
 public:
  explicit TemporaryFile(const fs::path& pattern_prefix) {
    std::string pattern = pattern_prefix.string() + "XXXXXX";
    std::vector<char> buffer(pattern.begin(), pattern.end());
    buffer.push_back('\0');
    const int fd = ::mkstemp(buffer.data());
    if (fd < 0)
      throw foon::IoError("cannot create a temporary file " + pattern + ": " +
                          std::strerror(errno));
    ::close(fd);
    path_ = buffer.data();
  }
  ~TemporaryFile() {
    if (!path_.empty()) ::unlink(path_.c_str());
  }
  TemporaryFile(const TemporaryFile&) = delete;
  TemporaryFile& operator=(const TemporaryFile&) = delete;
  const std::string& path() const { return path_; }
  void release() { path_.clear(); }

 private:
  std::string path_;
};

std::string last_lines(const std::string& text, std::size_t count) {
  std::size_t start = text.size();
  for (std::size_t seen = 0; start > 0 && seen <= count;) {
    --start;
    if (text[start] == '\n' && start + 1 < text.size()) ++seen;
  }
  std::string tail = text.substr(start);
  while (!tail.empty() && (tail.front() == '\n')) tail.erase(tail.begin());
  while (!tail.empty() && (tail.back() == '\n')) tail.pop_back();
  return tail;
}

/// Writes all bytes to a socket; false when the reader has gone away.
bool send_all(int fd, const unsigned char* data, std::size_t size) {
  while (size > 0) {
    const ssize_t n = ::send(fd, data, size, MSG_NOSIGNAL);
    if (n < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    data += n;
    size -= static_cast<std::size_t>(n);
  }
  return true;
}

std::string step_caption(const json& trial, double t) {
  if (!trial.contains("steps") || !trial["steps"].is_array()) return "";
  for (const auto& step : trial["steps"]) {
    if (!step.contains("sim_s_start") || !step["sim_s_start"].is_number() ||
        !step.contains("sim_s_end") || !step["sim_s_end"].is_number())
      continue;
    if (t >= step["sim_s_start"].get<double>() && t <= step["sim_s_end"].get<double>())
      return "  step " + std::to_string(step["index"].get<std::size_t>()) + " " +
             step["macro_action"].get<std::string>();
  }
  return "";
}

}  // namespace

std::string frame_caption(std::uint64_t seed, double t_s, const json& trial) {
  char time_text[48];
  std::snprintf(time_text, sizeof time_text, "seed %llu  t = %.1f s",
                static_cast<unsigned long long>(seed), t_s);
  return time_text + step_caption(trial, t_s);
}

std::string find_on_path(const std::string& name) {
  const char* path = std::getenv("PATH");
  if (path == nullptr) return "";
  const std::string dirs = path;
  std::size_t start = 0;
  while (start <= dirs.size()) {
    const std::size_t colon = std::min(dirs.find(':', start), dirs.size());
    const std::string dir = dirs.substr(start, colon - start);
    if (!dir.empty()) {
      const std::string candidate = dir + "/" + name;
      struct stat st {};
      if (::stat(candidate.c_str(), &st) == 0 && S_ISREG(st.st_mode) &&
          ::access(candidate.c_str(), X_OK) == 0)
        return dir;
    }
    start = colon + 1;
  }
  return "";
}

void write_video(const fs::path& out_dir, std::uint64_t seed, const fs::path& mp4) {
  const fs::path dir = trial_directory(out_dir, seed);
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    throw foon::InputError(dir.string() + ": no such trial directory (is " + std::to_string(seed) +
                           " a seed of the run in " + out_dir.string() + "?)");
  const json trial = read_trial_json(dir / "trial.json");
  const fs::path poses_file = dir / "poses.csv";
  const fs::path scene_path = scene_file(dir, 1, "before");
  if (!fs::is_regular_file(poses_file, ec) || !fs::is_regular_file(scene_path, ec))
    throw foon::InputError(dir.string() +
                           ": a video needs poses.csv and scene_1_before.json (a trial on the "
                           "simulated robot; a symbolic trial has neither)");
  const SnapshotScene base = parse_snapshot_scene(read_json_file(scene_path), scene_path.string());
  const PoseTrack track = read_poses_csv(poses_file);
  if (track.times_s.empty()) throw foon::InputError(poses_file.string() + ": no samples");

  const std::string ffmpeg_dir = find_on_path("ffmpeg");
  if (ffmpeg_dir.empty())
    throw foon::Error(
        "ffmpeg was not found on PATH: install it (Debian: apt-get install ffmpeg) to write "
        "videos");
  const std::string ffmpeg = ffmpeg_dir + "/ffmpeg";

  // Frame rate of the samples (median spacing), at least 1 Hz.
  std::vector<double> gaps;
  for (std::size_t i = 1; i < track.times_s.size(); ++i)
    gaps.push_back(track.times_s[i] - track.times_s[i - 1]);
  double rate = 10.0;
  if (!gaps.empty()) {
    std::nth_element(gaps.begin(), gaps.begin() + static_cast<std::ptrdiff_t>(gaps.size() / 2),
                     gaps.end());
    const double gap = gaps[gaps.size() / 2];
    if (gap > 0) rate = std::clamp(1.0 / gap, 1.0, 120.0);
  }
  char rate_text[32];
  std::snprintf(rate_text, sizeof rate_text, "%.3f", rate);

  const SnapshotCamera camera = snapshot_camera(base.table, 640, 480);
  const fs::path target_dir = mp4.has_parent_path() ? mp4.parent_path() : fs::path(".");
  TemporaryFile partial(target_dir / ("." + mp4.filename().string() + ".tmp-"));
  TemporaryFile log(fs::temp_directory_path() / "foon_exec_ffmpeg_log-");
  const std::string size = std::to_string(camera.width_px) + "x" + std::to_string(camera.height_px);
  std::vector<std::string> args = {
      ffmpeg,     "-hide_banner", "-loglevel",  "error",   "-y",         "-f",          "rawvideo",
      "-pix_fmt", "bgra",         "-s",         size,      "-framerate", rate_text,     "-i",
      "pipe:0",   "-an",          "-c:v",       "libx264", "-preset",    "veryfast",    "-pix_fmt",
      "yuv420p",  "-movflags",    "+faststart", "-f",      "mp4",        partial.path()};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);

  int sockets[2];
  if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, sockets) != 0)
    throw foon::IoError(std::string("cannot create a pipe to ffmpeg: ") + std::strerror(errno));
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, sockets[1], 0);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 2, log.path().c_str(), O_WRONLY | O_TRUNC, 0600);
  pid_t pid = 0;
  const int spawned = ::posix_spawn(&pid, ffmpeg.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(sockets[1]);
  if (spawned != 0) {
    ::close(sockets[0]);
    throw foon::Error("cannot run " + ffmpeg + ": " + std::strerror(spawned));
  }

  std::vector<unsigned char> frame;
  bool delivered = true;
  try {
    for (std::size_t i = 0; i < track.times_s.size() && delivered; ++i) {
      const SnapshotScene scene = posed_scene(base, track, i);
      render_snapshot_bgra(scene, camera, frame_caption(seed, scene.t_s, trial), frame);
      delivered = send_all(sockets[0], frame.data(), frame.size());
    }
  } catch (...) {
    ::close(sockets[0]);
    int ignored = 0;
    ::waitpid(pid, &ignored, 0);
    throw;
  }
  ::close(sockets[0]);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (!delivered || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::string output;
    try {
      output = last_lines(read_text_file(log.path()), 5);
    } catch (const foon::Error&) {
    }
    throw foon::Error(
        "ffmpeg failed writing " + mp4.string() +
        (WIFEXITED(status) ? " (exit code " + std::to_string(WEXITSTATUS(status)) + ")" : "") +
        (output.empty() ? std::string() : ": " + output));
  }
  const mode_t mask = ::umask(0);
  ::umask(mask);
  if (::chmod(partial.path().c_str(), 0666 & ~mask) != 0 ||
      std::rename(partial.path().c_str(), mp4.c_str()) != 0)
    throw foon::IoError("cannot write " + mp4.string() + ": " + std::strerror(errno));
  partial.release();
}

}  // namespace foon_exec
