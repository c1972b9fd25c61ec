#include "foon/motion/inverse_kinematics.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <random>

#include "foon/error.hpp"
#include "foon/motion/forward_kinematics.hpp"
#include "motion/robot_paths.hpp"

// ---- allocation counting ---------------------------------------------------
// This test executable replaces malloc & co. by forwarding versions that count
// calls while `g_count_allocations` is set (glibc documents replacing these
// functions; operator new goes through malloc). Compiled only for glibc
// without sanitizers, which bring their own allocator.
#if defined(__GLIBC__) && !defined(__SANITIZE_ADDRESS__) && !defined(__SANITIZE_THREAD__)
#define FOON_COUNT_ALLOCATIONS 1
namespace {
std::atomic<bool> g_count_allocations{false};
std::atomic<long> g_allocations{0};
void note_allocation() {
  if (g_count_allocations.load(std::memory_order_relaxed)) g_allocations.fetch_add(1);
}
}  // namespace
extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* __libc_memalign(std::size_t, std::size_t);
void __libc_free(void*);
void* malloc(std::size_t size) {
  note_allocation();
  return __libc_malloc(size);
}
void* calloc(std::size_t n, std::size_t size) {
  note_allocation();
  return __libc_calloc(n, size);
}
void* realloc(void* p, std::size_t size) {
  note_allocation();
  return __libc_realloc(p, size);
}
void* aligned_alloc(std::size_t alignment, std::size_t size) {
  note_allocation();
  return __libc_memalign(alignment, size);
}
int posix_memalign(void** out, std::size_t alignment, std::size_t size) {
  note_allocation();
  *out = __libc_memalign(alignment, size);
  return *out ? 0 : 12 /* ENOMEM */;
}
void free(void* p) { __libc_free(p); }
}
#endif

namespace foon {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

/// The fixed home of the global test: elbow bent, tool pointing down, in front.
Eigen::VectorXd home() {
  Eigen::VectorXd q(7);
  q << 0.0, 0.5, 0.0, -1.5, 0.0, 1.14, 0.0;
  return q;
}

Eigen::VectorXd random_configuration(const KinematicModel& model, std::mt19937& rng) {
  Eigen::VectorXd q(static_cast<Eigen::Index>(model.dof()));
  for (Eigen::Index i = 0; i < q.size(); ++i)
    q[i] = std::uniform_real_distribution<double>(model.position_min()[i],
                                                  model.position_max()[i])(rng);
  return q;
}

double position_error(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return (a.translation() - b.translation()).norm();
}
double orientation_error(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle();
}

TEST(InverseKinematics, ReachesAThousandRandomReachablePosesFromAFixedHome) {
  const auto model = KinematicModel::from_file(test::iiwa7_urdf());
  IkOptions options;
  options.max_restarts = 10;
  IkSolver ik(model, options);
  IkSolver ik_single(model);  // one attempt, no restarts: reported, not required
  std::mt19937 rng(20240604);
  int reached = 0, reached_single = 0, claimed_converged = 0;
  for (int k = 0; k < 1000; ++k) {
    const Eigen::Isometry3d target = tip_pose(model, random_configuration(model, rng));
    Eigen::VectorXd q = home();
    const IkResult result = ik.solve(target, q);
    ASSERT_TRUE(model.within_limits(q));
    const Eigen::Isometry3d reached_pose = tip_pose(model, q);
    const double pe = position_error(reached_pose, target),
                 oe = orientation_error(reached_pose, target);
    // The reported errors are those of the returned configuration.
    EXPECT_NEAR(result.position_error_m, pe, 1e-9);
    EXPECT_NEAR(result.orientation_error_rad, oe, 1e-7);
    if (result.converged) {
      ++claimed_converged;
      EXPECT_LE(pe, options.position_tolerance_m);
      EXPECT_LE(oe, options.orientation_tolerance_rad);
    }
    if (pe <= 1e-3 && oe <= 1.0 * kDeg) ++reached;
    Eigen::VectorXd q_single = home();
    ik_single.solve(target, q_single);
    const Eigen::Isometry3d single_pose = tip_pose(model, q_single);
    if (position_error(single_pose, target) <= 1e-3 &&
        orientation_error(single_pose, target) <= 1.0 * kDeg)
      ++reached_single;
  }
  RecordProperty("reached_of_1000", reached);
  RecordProperty("reached_single_attempt_of_1000", reached_single);
  std::printf("reached %d/1000 (single attempt from home: %d/1000)\n", reached, reached_single);
  EXPECT_GE(reached, 990);
  EXPECT_EQ(claimed_converged, reached);
}

TEST(InverseKinematics, WarmStartedTrackingConvergesInAFewIterations) {
  const auto model = KinematicModel::from_file(test::iiwa7_urdf());
  IkSolver ik(model);
  Eigen::VectorXd q = home();
  const Eigen::Isometry3d start = tip_pose(model, q);
  int worst = 0;
  // A circle of 10 cm radius at 0.2 m/s sampled at 1 kHz (3 s).
  for (int step = 1; step <= 3000; ++step) {
    const double t = step * 1e-3, w = 2.0;
    Eigen::Isometry3d target = start;
    target.translation() +=
        Eigen::Vector3d(0.1 * (std::cos(w * t) - 1.0), 0.1 * std::sin(w * t), 0.0);
    target.linear() =
        Eigen::AngleAxisd(0.2 * std::sin(w * t), Eigen::Vector3d::UnitX()) * start.linear();
    const IkResult r = ik.solve(target, q);
    ASSERT_TRUE(r.converged) << "step " << step;
    worst = std::max(worst, r.iterations);
  }
  EXPECT_LE(worst, 4);
}

TEST(InverseKinematics, RespectsLimitsAndReportsAnUnreachableTarget) {
  const auto model = KinematicModel::from_file(test::iiwa7_urdf());
  IkSolver ik(model);
  Eigen::VectorXd q = home();
  Eigen::Isometry3d far = Eigen::Isometry3d::Identity();
  far.translation() = Eigen::Vector3d(2.0, 0.0, 0.5);  // beyond the 1.07 m reach from A2
  const IkResult r = ik.solve(far, q);
  EXPECT_FALSE(r.converged);
  EXPECT_EQ(r.iterations, ik.options().max_iterations);
  EXPECT_GT(r.position_error_m, 0.5);
  EXPECT_TRUE(model.within_limits(q));
  EXPECT_NEAR(r.position_error_m, (tip_pose(model, q).translation() - far.translation()).norm(),
              1e-9);
}

TEST(InverseKinematics, SolvesTheTiltedChainWithPrismaticAndContinuousJoints) {
  const auto model = KinematicModel::from_file(test::tilted_chain_urdf());
  // 4 joints cannot reach an arbitrary 6-D pose; targets are FK of random q,
  // so solutions exist. Restarts make this robust.
  IkOptions options;
  options.max_restarts = 20;
  options.max_iterations = 200;
  IkSolver ik(model, options);
  std::mt19937 rng(3);
  int reached = 0;
  for (int k = 0; k < 100; ++k) {
    Eigen::VectorXd q_true(4);
    q_true << std::uniform_real_distribution<double>(-2.4, 2.4)(rng),
        std::uniform_real_distribution<double>(-1.9, 1.9)(rng),
        std::uniform_real_distribution<double>(-0.04, 0.14)(rng),
        std::uniform_real_distribution<double>(-3, 3)(rng);
    const Eigen::Isometry3d target = tip_pose(model, q_true);
    Eigen::VectorXd q = Eigen::VectorXd::Zero(4);
    if (ik.solve(target, q).converged) ++reached;
    EXPECT_TRUE(model.within_limits(q));
  }
  EXPECT_GE(reached, 95);
}

TEST(InverseKinematics, RejectsBadSeedsAndOptions) {
  const auto model = KinematicModel::from_file(test::iiwa7_urdf());
  IkSolver ik(model);
  Eigen::VectorXd short_seed = Eigen::VectorXd::Zero(6);
  EXPECT_THROW(ik.solve(Eigen::Isometry3d::Identity(), short_seed), InputError);
  Eigen::VectorXd outside = Eigen::VectorXd::Zero(7);
  outside[1] = 2.5;  // A2 limit is 120 deg = 2.094 rad
  EXPECT_THROW(ik.solve(Eigen::Isometry3d::Identity(), outside), InputError);
  IkOptions bad;
  bad.position_tolerance_m = 0;
  EXPECT_THROW(IkSolver(model, bad), InputError);
  IkOptions bad_posture;
  bad_posture.posture = Eigen::VectorXd::Zero(3);
  EXPECT_THROW(IkSolver(model, bad_posture), InputError);
}

#ifdef FOON_COUNT_ALLOCATIONS
TEST(InverseKinematics, SolveDoesNotAllocate) {
  const auto model = KinematicModel::from_file(test::iiwa7_urdf());
  IkOptions options;
  options.max_restarts = 3;
  IkSolver ik(model, options);
  std::mt19937 rng(11);
  std::vector<Eigen::Isometry3d> targets;
  for (int k = 0; k < 50; ++k) targets.push_back(tip_pose(model, random_configuration(model, rng)));
  Eigen::VectorXd q = home();
  // Sanity check of the counter itself.
  g_count_allocations = true;
  void* probe = std::malloc(64);
  g_count_allocations = false;
  std::free(probe);
  ASSERT_EQ(g_allocations.exchange(0), 1);

  int iterations = 0;
  g_count_allocations = true;
  for (const auto& target : targets) iterations += ik.solve(target, q).iterations;
  g_count_allocations = false;
  EXPECT_EQ(g_allocations.load(), 0) << "over " << iterations << " iterations";
  EXPECT_GT(iterations, 100);
}
#endif

}  // namespace
}  // namespace foon
