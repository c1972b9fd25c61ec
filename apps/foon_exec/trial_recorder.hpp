// foon_exec --out DIR: what one trial writes to DIR/trial_<seed>/ (besides the
// macro and micro PDDL and plans, which the HierarchicalPlanner writes there
// as its problem_directory):
//
//   trial.json      {"seed", "recipe", "mode": "symbolic"|"bullet", "success",
//                    "failure": str|null, "failure_kind": str|null, "failed_step": int|null
//                    (1-based; as in the --json report, report.hpp),
//                    "left_out": [str], "macro_plan": ["(pour_vodka_0)", ...],
//                    "macro_planning_s",
//                    "steps": [{"index": 1-based, "macro_action", "micro_plan": ["(...)", ...],
//                               "planning_s", "sim_s_start", "sim_s_end" (null in symbolic mode),
//                               "success", "reason": str|null,
//                               "micro_actions": [...] (skill_search.hpp: each micro action tried,
//                                                with its failure kind, strategy and rejected
//                                                candidates)}],
//                    "repairs": [{"level": "micro"|"macro", "step": 1-based, "cause": str,
//                                 "replanned": bool, "detail": str}]}
//   macro_plan.txt  the macro plan in force at the end, one "(action)" per line (empty: none found)
//   step_<k>_<action>.before.txt / .after.txt   the atoms perceived when macro step k
//                   (1-based) starts and ends, one "(on cell_0_1 cup)" per line, sorted
//   Bullet only:
//   trajectory.csv  t_s,step,x_m,y_m,z_m,qw,qx,qy,qz,a1_rad..a7_rad,gripper_m at 50 Hz (every
//                   20th 1 kHz step); step = 1-based macro step; x..qz the tcp in the world
//   poses.csv       t_s,body,x_m,y_m,z_m,qw,qx,qy,qz at 10 Hz: one row per scene object (its
//                   object frame: the centre of its outer shape) and per robot URDF link
//   scene_<k>_before.json / scene_<k>_after.json   the scene when step k starts / ends:
//                   {"t_s", "table": {"position_m", "orientation_wxyz", "size_m"} (the top slab's
//                    centre and extents), "objects": [{"name", "shape": "box"|"cylinder",
//                    "size_m" (box: edges; cylinder: [d, d, height], axis along local z),
//                    "position_m", "orientation_wxyz", "upright" (perceived is-upright)}],
//                    "robot": {"joints_rad": [7], "links": [{"name", "position_m",
//                    "orientation_wxyz"}]}}
// Times t_s are simulated seconds since the robot started (the clock of the
// trial's "sim_s"); metres, radians, the world frame (z up).
//
// Every file appears whole: JSON and text files are written atomically
// (pddl::write_text_file_atomically); the CSV files are streamed to
// <name>.csv.tmp and renamed when the trial ends (a killed run may leave the
// .tmp files and a folder without trial.json; a trial that throws removes its
// .tmp files). The trial folder is emptied when the trial starts (stale files
// of an earlier run would not match). Errors: foon::IoError naming the file.
//
// Header-only for the same reason as report.hpp.
#pragma once

#include <unistd.h>

#include <Eigen/Geometry>
#include <cerrno>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <system_error>
#include <vector>

#include "foon/error.hpp"
#include "foon/exec/symbolic_trial.hpp"
#include "foon/pddl/writer.hpp"
#include "foon/planning/hierarchical_planner.hpp"
#include "foon/scene/scene.hpp"
#include "foon/sim/bullet_robot.hpp"
#include "foon/sim/bullet_world.hpp"
#include "foon/sim/urdf_multibody.hpp"
#include "report.hpp"
#include "skill_search.hpp"

namespace foon_exec {

/// Creates `dir` (and its parents). Throws foon::IoError naming it when it
/// cannot be created or is not a writable directory.
inline void create_output_directory(const std::filesystem::path& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec)
    throw foon::IoError("cannot create the output directory " + dir.string() + ": " + ec.message());
  if (!std::filesystem::is_directory(dir, ec))
    throw foon::IoError("the output directory " + dir.string() + " is not a directory");
  if (::access(dir.c_str(), W_OK | X_OK) != 0)
    throw foon::IoError("cannot write to the output directory " + dir.string() + ": " +
                        std::strerror(errno));
}

/// DIR/trial_<seed>
inline std::filesystem::path trial_output_directory(const std::filesystem::path& out,
                                                    std::uint64_t seed) {
  return out / ("trial_" + std::to_string(seed));
}

namespace detail {

inline nlohmann::json vector_json(const Eigen::Vector3d& v) {
  return nlohmann::json::array({v.x(), v.y(), v.z()});
}
inline nlohmann::json quaternion_json(const Eigen::Quaterniond& q) {
  return nlohmann::json::array({q.w(), q.x(), q.y(), q.z()});
}
inline Eigen::Quaterniond rotation_of(const Eigen::Isometry3d& T) {
  return Eigen::Quaterniond(T.linear()).normalized();
}

/// Appends "x,y,z,qw,qx,qy,qz" of a pose.
inline void pose_fields(std::ostream& out, const Eigen::Isometry3d& T) {
  const Eigen::Quaterniond q = rotation_of(T);
  const Eigen::Vector3d& p = T.translation();
  out << p.x() << ',' << p.y() << ',' << p.z() << ',' << q.w() << ',' << q.x() << ',' << q.y()
      << ',' << q.z();
}

/// A CSV streamed to <file>.tmp and renamed to <file> by commit(); removed if never committed.
class StreamedFile {
 public:
  explicit StreamedFile(std::filesystem::path file)
      : file_(std::move(file)), tmp_(file_.string() + ".tmp") {
    out_.open(tmp_, std::ios::binary | std::ios::trunc);
    if (!out_) throw foon::IoError("cannot write " + tmp_.string() + ": " + std::strerror(errno));
    out_ << std::setprecision(6) << std::fixed;
  }
  ~StreamedFile() {
    if (committed_) return;
    out_.close();
    std::error_code ec;
    std::filesystem::remove(tmp_, ec);
  }
  StreamedFile(const StreamedFile&) = delete;
  StreamedFile& operator=(const StreamedFile&) = delete;
  std::ostream& out() { return out_; }
  void commit() {
    out_.flush();
    const bool ok = static_cast<bool>(out_);
    out_.close();
    if (!ok || out_.fail()) throw foon::IoError("cannot write " + tmp_.string() + " (disk full?)");
    std::error_code ec;
    std::filesystem::rename(tmp_, file_, ec);
    if (ec)
      throw foon::IoError("cannot rename " + tmp_.string() + " to " + file_.string() + ": " +
                          ec.message());
    committed_ = true;
  }

 private:
  std::filesystem::path file_, tmp_;
  std::ofstream out_;
  bool committed_ = false;
};

}  // namespace detail

/// Records one trial into DIR/trial_<seed>/ (see the top of this file). Give it
/// to the trial as its observer; in Bullet, call attach_bullet() from
/// BulletTrialOptions::on_world_ready and sample() from the executor's
/// on_sample (every 20 ms); call finish() with the trial's result.
class TrialRecorder : public foon::HierarchicalObserver {
 public:
  TrialRecorder(std::filesystem::path trial_dir, std::string recipe, std::string mode,
                std::uint64_t seed)
      : dir_(std::move(trial_dir)),
        recipe_(std::move(recipe)),
        mode_(std::move(mode)),
        seed_(seed) {
    std::error_code ec;
    std::filesystem::remove_all(dir_, ec);
    if (ec) throw foon::IoError("cannot empty " + dir_.string() + ": " + ec.message());
    create_output_directory(dir_);
  }

  const std::filesystem::path& directory() const { return dir_; }

  /// The Bullet world of the trial is ready (see BulletTrialOptions::on_world_ready).
  void attach_bullet(const foon::sim::Scene& scene, foon::sim::BulletWorld& world,
                     foon::sim::BulletRobot& robot) {
    scene_ = &scene;
    world_ = &world;
    robot_ = &robot;
    t0_s_ = world.time_s();
    trajectory_ = std::make_unique<detail::StreamedFile>(dir_ / "trajectory.csv");
    trajectory_->out()
        << "t_s,step,x_m,y_m,z_m,qw,qx,qy,qz,a1_rad,a2_rad,a3_rad,a4_rad,a5_rad,a6_rad,a7_rad,"
           "gripper_m\n";
    poses_ = std::make_unique<detail::StreamedFile>(dir_ / "poses.csv");
    poses_->out() << "t_s,body,x_m,y_m,z_m,qw,qx,qy,qz\n";
    write_poses(0.0);
  }

  /// Simulated seconds since the robot started, for a world time (Bullet).
  double sim_time(double world_time_s) const {
    return std::round((world_time_s - t0_s_) * 1e6) /
           1e6;  // whole microseconds: 21.727, not 21.727000000000004
  }

  /// One sample of the executor's on_sample (every 20 ms: 50 Hz); every
  /// fifth also writes the poses (10 Hz).
  void sample(double world_time_s, const Eigen::Isometry3d& T_world_tcp, const Eigen::VectorXd& q,
              double gripper_opening_m) {
    if (!trajectory_) return;
    const double t = sim_time(world_time_s);
    std::ostream& out = trajectory_->out();
    out << t << ',' << step_ + 1 << ',';
    detail::pose_fields(out, T_world_tcp);
    for (Eigen::Index i = 0; i < q.size(); ++i) out << ',' << q[i];
    out << ',' << gripper_opening_m << '\n';
    if (++samples_ % 5 == 0) write_poses(t);
  }

  void on_macro_plan(const std::vector<foon::pddl::PlanStep>&, double,
                     std::size_t first_step) override {
    steps_.erase(steps_.lower_bound(first_step), steps_.end());
  }
  void on_step_start(std::size_t step, const foon::pddl::PlanStep& macro_step,
                     const foon::PredicateSet& perceived) override {
    step_ = step;
    StepTimes& times = steps_[step];
    times = StepTimes{};
    times.macro_action = macro_step.action;
#if FOON_WITH_BULLET  // without Bullet no world is attached
    if (world_) times.sim_start_s = sim_time(world_->time_s());
#endif
    write_atoms(step, "before", perceived);
#if FOON_WITH_BULLET
    if (world_) write_scene(step, "before", perceived);
#endif
  }
  void on_step_end(std::size_t step, const foon::PredicateSet& perceived, bool success) override {
    StepTimes& times = steps_[step];
    times.success = success;
#if FOON_WITH_BULLET  // without Bullet no world is attached
    if (world_) times.sim_end_s = sim_time(world_->time_s());
#endif
    write_atoms(step, "after", perceived);
#if FOON_WITH_BULLET
    if (world_) write_scene(step, "after", perceived);
#endif
  }

  /// Writes trial.json and macro_plan.txt and puts the CSV files in place.
  void finish(const foon::sim::SymbolicTrial& trial) {
    std::string plan_text;
    nlohmann::json macro_plan = nlohmann::json::array();
    for (const foon::pddl::PlanStep& step : trial.macro_plan) {
      plan_text += step.text() + "\n";
      macro_plan.push_back(step.text());
    }
    foon::pddl::write_text_file_atomically(dir_ / "macro_plan.txt", plan_text);
    nlohmann::json steps = nlohmann::json::array();
    for (std::size_t i = 0; i < trial.steps.size(); ++i) {
      const foon::MacroStepRecord& record = trial.steps[i];
      const auto times = steps_.find(record.index);
      const bool last = i + 1 == trial.steps.size();
      const bool success = times != steps_.end() && times->second.success
                               ? *times->second.success
                               : !(last && trial.failure);
      nlohmann::json micro_plan = nlohmann::json::array();
      for (const foon::pddl::PlanStep& micro : record.micro_plan)
        micro_plan.push_back(micro.text());
      const auto number = [](const std::optional<double>& v) {
        return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
      };
      steps.push_back(
          {{"index", record.index + 1},
           {"macro_action", record.macro_action},
           {"micro_plan", micro_plan},
           {"planning_s", record.planning_s},
           {"sim_s_start",
            times != steps_.end() ? number(times->second.sim_start_s) : nlohmann::json(nullptr)},
           {"sim_s_end",
            times != steps_.end() ? number(times->second.sim_end_s) : nlohmann::json(nullptr)},
           {"success", success},
           {"reason", !success && trial.failure_reason ? nlohmann::json(*trial.failure_reason)
                                                       : nlohmann::json(nullptr)},
           {"micro_actions", micro_actions_json(record)}});
    }
    nlohmann::json repairs = nlohmann::json::array();
    for (const foon::RepairRecord& repair : trial.repairs)
      repairs.push_back(
          {{"level", repair.level == foon::RepairRecord::Level::Micro ? "micro" : "macro"},
           {"step", repair.step + 1},
           {"cause", repair.cause.text()},
           {"replanned", repair.replanned},
           {"detail", repair.detail}});
    const nlohmann::json doc{
        {"seed", seed_},
        {"recipe", recipe_},
        {"mode", mode_},
        {"success", trial.success},
        {"failure", trial.failure ? nlohmann::json(*trial.failure) : nlohmann::json(nullptr)},
        {"failure_kind",
         trial.success ? nlohmann::json(nullptr) : nlohmann::json(trial.failure_kind)},
        {"failed_step", !trial.success && trial.failed_step ? nlohmann::json(*trial.failed_step + 1)
                                                            : nlohmann::json(nullptr)},
        {"left_out", trial.left_out},
        {"macro_plan", macro_plan},
        {"macro_planning_s", trial.macro_planning_s},
        {"steps", steps},
        {"repairs", repairs}};
    if (trajectory_) trajectory_->commit();
    if (poses_) poses_->commit();
    foon::pddl::write_text_file_atomically(dir_ / "trial.json", doc.dump(2) + "\n");
    world_ = nullptr;  // the world goes away with the trial
    robot_ = nullptr;
    scene_ = nullptr;
  }

  /// "step_<k>_<action>" (k 1-based), the stem of a step's files (as the planner names them).
  std::string step_stem(std::size_t step) const {
    const auto it = steps_.find(step);
    return "step_" + std::to_string(step + 1) + "_" +
           (it != steps_.end() ? it->second.macro_action : "");
  }

 private:
  struct StepTimes {
    std::string macro_action;
    std::optional<double> sim_start_s, sim_end_s;
    std::optional<bool> success;
  };

  void write_atoms(std::size_t step, const char* side, const foon::PredicateSet& perceived) const {
    std::string text;
    for (const foon::pddl::Atom& atom : perceived)
      text += foon::to_string(atom) + "\n";  // a set: sorted
    foon::pddl::write_text_file_atomically(dir_ / (step_stem(step) + "." + side + ".txt"), text);
  }

  void write_poses(double t_s) {
    std::ostream& out = poses_->out();
    for (const foon::sim::WorldObject& object : world_->objects()) {
      out << t_s << ',' << object.spec.name << ',';
      detail::pose_fields(out, world_->T_world_object(object.spec.name));
      out << '\n';
    }
    const foon::sim::UrdfMultiBody& body = robot_->multibody();
    for (const std::string& link : body.link_names()) {
      out << t_s << ',' << link << ',';
      detail::pose_fields(out, body.T_world_link(link));
      out << '\n';
    }
  }

  void write_scene(std::size_t step, const char* side, const foon::PredicateSet& perceived) const {
    using nlohmann::json;
    const foon::sim::Table& table = scene_->table;
    const Eigen::Isometry3d T_world_table = world_->T_world_table();
    json objects = json::array();
    for (const foon::sim::WorldObject& object : world_->objects()) {
      const foon::sim::Shape& shape = object.spec.shape;
      Eigen::Isometry3d T = world_->T_world_object(object.spec.name);
      Eigen::Vector3d size = shape.box_size_m;
      const bool cylinder = shape.kind == foon::sim::Shape::Kind::Cylinder;
      if (cylinder) {
        size = Eigen::Vector3d(2.0 * shape.radius_m, 2.0 * shape.radius_m, shape.length_m);
        // The file's cylinders have their axis along local z: turn object x onto it.
        if (shape.axis == foon::sim::Shape::Axis::X)
          T.linear() = T.linear() *
                       Eigen::AngleAxisd(M_PI / 2.0, Eigen::Vector3d::UnitY()).toRotationMatrix();
      }
      objects.push_back(
          {{"name", object.spec.name},
           {"shape", cylinder ? "cylinder" : "box"},
           {"size_m", detail::vector_json(size)},
           {"position_m", detail::vector_json(T.translation())},
           {"orientation_wxyz", detail::quaternion_json(detail::rotation_of(T))},
           {"upright", perceived.count(foon::pddl::Atom{"is-upright", {object.spec.name}}) > 0}});
    }
    const foon::sim::UrdfMultiBody& body = robot_->multibody();
    json links = json::array();
    for (const std::string& link : body.link_names()) {
      const Eigen::Isometry3d T = body.T_world_link(link);
      links.push_back({{"name", link},
                       {"position_m", detail::vector_json(T.translation())},
                       {"orientation_wxyz", detail::quaternion_json(detail::rotation_of(T))}});
    }
    json joints = json::array();
    const Eigen::VectorXd q = robot_->arm_positions();
    for (Eigen::Index i = 0; i < q.size(); ++i) joints.push_back(q[i]);
    const json scene{
        {"t_s", sim_time(world_->time_s())},
        {"table",
         {{"position_m", detail::vector_json(T_world_table *
                                             Eigen::Vector3d(0.0, 0.0, -0.5 * table.thickness_m))},
          {"orientation_wxyz", detail::quaternion_json(detail::rotation_of(T_world_table))},
          {"size_m", json::array({table.size_m.x(), table.size_m.y(), table.thickness_m})}}},
        {"objects", objects},
        {"robot", {{"joints_rad", joints}, {"links", links}}}};
    foon::pddl::write_text_file_atomically(
        dir_ / ("scene_" + std::to_string(step + 1) + "_" + side + ".json"), scene.dump(2) + "\n");
  }

  std::filesystem::path dir_;
  std::string recipe_, mode_;
  std::uint64_t seed_;
  std::map<std::size_t, StepTimes> steps_;  // by 0-based step
  std::size_t step_ = 0;
  const foon::sim::Scene* scene_ = nullptr;
  foon::sim::BulletWorld* world_ = nullptr;
  foon::sim::BulletRobot* robot_ = nullptr;
  double t0_s_ = 0.0;
  std::size_t samples_ = 0;
  std::unique_ptr<detail::StreamedFile> trajectory_, poses_;
};

}  // namespace foon_exec
