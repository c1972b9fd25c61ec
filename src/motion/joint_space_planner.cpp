// plan_joint_path(): OMPL RRT-Connect in joint space, then greedy shortcutting
// (foon/motion/joint_space_planner.hpp).
#include "foon/motion/joint_space_planner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/datastructures/NearestNeighborsLinear.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>

#include "foon/error.hpp"

namespace foon {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

/// Uniform samples from a sampler seeded by the caller, not by the process.
class SeededSampler : public ob::RealVectorStateSampler {
 public:
  SeededSampler(const ob::StateSpace* space, std::uint32_t seed) : RealVectorStateSampler(space) {
    rng_.setLocalSeed(seed);
  }
};

/// RRT-Connect whose own random choices come from the caller's seed, with
/// exact (linear) nearest neighbours: the same query gives the same tree.
class SeededRRTConnect : public og::RRTConnect {
 public:
  SeededRRTConnect(const ob::SpaceInformationPtr& si, std::uint32_t seed) : RRTConnect(si) {
    rng_.setLocalSeed(seed);
    setNearestNeighbors<ompl::NearestNeighborsLinear>();
  }
};

Eigen::VectorXd to_vector(const ob::State* s, std::size_t n) {
  const auto* r = s->as<ob::RealVectorStateSpace::StateType>();
  Eigen::VectorXd q(static_cast<Eigen::Index>(n));
  for (std::size_t i = 0; i < n; ++i) q[static_cast<Eigen::Index>(i)] = r->values[i];
  return q;
}

bool within(const Eigen::VectorXd& q, const Eigen::VectorXd& lo, const Eigen::VectorXd& hi) {
  return (q.array() >= lo.array()).all() && (q.array() <= hi.array()).all();
}

}  // namespace

std::string to_string(JointPathStatus status) {
  switch (status) {
    case JointPathStatus::Solved:
      return "solved";
    case JointPathStatus::StartInvalid:
      return "start-invalid";
    case JointPathStatus::GoalInvalid:
      return "goal-invalid";
    case JointPathStatus::NoPathInTime:
      return "no-path-in-time";
  }
  return "unknown";
}

bool joint_motion_valid(const Eigen::VectorXd& a, const Eigen::VectorXd& b,
                        const JointStateValid& valid, double check_step_rad, std::size_t* checks) {
  const double longest = (b - a).cwiseAbs().maxCoeff();
  const int n = std::max(1, static_cast<int>(std::ceil(longest / check_step_rad)));
  for (int k = 0; k <= n; ++k) {
    if (checks) ++*checks;
    if (!valid(a + (b - a) * (double(k) / n))) return false;
  }
  return true;
}

std::vector<Eigen::VectorXd> shortcut_joint_path(std::vector<Eigen::VectorXd> path,
                                                 const JointStateValid& valid, double step_rad,
                                                 int passes, std::size_t* checks) {
  for (int pass = 0; pass < passes && path.size() > 2; ++pass) {
    std::vector<Eigen::VectorXd> out{path.front()};
    std::size_t i = 0;
    while (i + 1 < path.size()) {
      std::size_t j = path.size() - 1;
      while (j > i + 1 && !joint_motion_valid(path[i], path[j], valid, step_rad, checks)) --j;
      out.push_back(path[j]);
      i = j;
    }
    const bool unchanged = out.size() == path.size();
    path = std::move(out);
    if (unchanged) break;
  }
  return path;
}

JointPathResult plan_joint_path(const Eigen::VectorXd& lower_rad, const Eigen::VectorXd& upper_rad,
                                const Eigen::VectorXd& start_rad, const Eigen::VectorXd& goal_rad,
                                const JointStateValid& valid,
                                const JointPathPlannerOptions& options) {
  const Eigen::Index n = lower_rad.size();
  if (n == 0 || upper_rad.size() != n || start_rad.size() != n || goal_rad.size() != n)
    throw InputError("plan_joint_path: the bounds, start and goal need one entry per joint");
  if ((lower_rad.array() > upper_rad.array()).any())
    throw InputError("plan_joint_path: a lower bound is above its upper bound");
  if (!(options.check_step_rad > 0) || !(options.time_limit_s > 0))
    throw InputError("plan_joint_path: check_step_rad and time_limit_s must be positive");

  JointPathResult result;
  std::size_t checks = 0;
  const auto counted = [&](const Eigen::VectorXd& q) {
    ++checks;
    return valid(q);
  };
  if (!within(start_rad, lower_rad, upper_rad) || !counted(start_rad)) {
    result.status = JointPathStatus::StartInvalid;
    result.state_checks = checks;
    return result;
  }
  if (!within(goal_rad, lower_rad, upper_rad) || !counted(goal_rad)) {
    result.status = JointPathStatus::GoalInvalid;
    result.state_checks = checks;
    return result;
  }
  const Clock::time_point search_start = Clock::now();
  if (joint_motion_valid(start_rad, goal_rad, valid, options.check_step_rad, &checks)) {
    result.status = JointPathStatus::Solved;
    result.waypoints_rad = {start_rad, goal_rad};
    result.search_s = seconds_since(search_start);
    result.state_checks = checks;
    return result;
  }

  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
  const auto dof = static_cast<unsigned int>(n);
  auto space = std::make_shared<ob::RealVectorStateSpace>(dof);
  ob::RealVectorBounds bounds(dof);
  for (unsigned int i = 0; i < dof; ++i) {
    bounds.setLow(i, lower_rad[i]);
    bounds.setHigh(i, upper_rad[i]);
  }
  space->setBounds(bounds);
  const std::uint32_t seed = options.seed;
  space->setStateSamplerAllocator(
      [seed](const ob::StateSpace* s) { return std::make_shared<SeededSampler>(s, seed); });
  og::SimpleSetup setup(space);
  setup.setStateValidityChecker([&](const ob::State* s) { return counted(to_vector(s, dof)); });
  // OMPL checks motions every resolution x the space's extent (Euclidean):
  // no joint then moves further than check_step_rad between checked states.
  setup.getSpaceInformation()->setStateValidityCheckingResolution(
      std::min(1.0, options.check_step_rad / space->getMaximumExtent()));
  auto planner = std::make_shared<SeededRRTConnect>(setup.getSpaceInformation(), seed);
  if (options.range_rad > 0) planner->setRange(options.range_rad);
  setup.setPlanner(planner);
  ob::ScopedState<> start(space), goal(space);
  for (unsigned int i = 0; i < dof; ++i) {
    start[i] = start_rad[i];
    goal[i] = goal_rad[i];
  }
  setup.setStartAndGoalStates(start, goal);
  const ob::PlannerStatus status = setup.solve(options.time_limit_s);
  result.search_s = seconds_since(search_start);
  if (status != ob::PlannerStatus::EXACT_SOLUTION) {
    result.status = JointPathStatus::NoPathInTime;
    result.state_checks = checks;
    return result;
  }
  std::vector<Eigen::VectorXd> path;
  for (const ob::State* s : setup.getSolutionPath().getStates()) path.push_back(to_vector(s, dof));
  path.front() = start_rad;
  path.back() = goal_rad;
  const Clock::time_point shortcut_start = Clock::now();
  result.waypoints_rad = shortcut_joint_path(std::move(path), valid, options.check_step_rad,
                                             options.shortcut_passes, &checks);
  result.shortcut_s = seconds_since(shortcut_start);
  result.status = JointPathStatus::Solved;
  result.state_checks = checks;
  return result;
}

}  // namespace foon
