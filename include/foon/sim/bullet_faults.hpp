// foon::BulletFaults: the faults of foon/exec/fault_injection.hpp made in the
// Bullet world, by the environment (a person, a bump), after which physics
// alone decides what happens:
//   slip     the grasp constraint is released while the arm holds the item
//            up before the transport; it falls (it may tip, roll, or land on
//            something);
//   perturb  an impulse of 0.4 N s in a random horizontal direction on the
//            held item; the grasp may hold;
//   knock    an item standing alone on a cell, not named by the action, is
//            lifted 3 cm above a free cell of its size and let go;
//   block    such an item, of the cell's size and not a container (an
//            obstacle), is let go 3 cm above the
//            cell the action places on;
//   tip      an upright small container standing alone, not named by the
//            action, is leaned 70 degrees about a random horizontal axis
//            (its bottom just above the table) and let go; when it ends
//            on its side its ingredients spill
//            (BulletSkillExecutor::spill), and the fault is not recoverable
//            when it had any.
// After a fault the world steps 1 s (the robot holding its pose) so that
// what fell comes to rest. An object that leaves the table makes the fault
// not recoverable.
#pragma once

#include "foon/exec/fault_injection.hpp"
#include "foon/sim/bullet_robot.hpp"
#include "foon/sim/bullet_skill_executor.hpp"
#include "foon/sim/bullet_world.hpp"

namespace foon {

class BulletFaults : public FaultTarget {
 public:
  /// All three must outlive this object.
  BulletFaults(sim::BulletWorld& world, sim::BulletRobot& robot, BulletSkillExecutor& executor)
      : world_(world), robot_(robot), executor_(executor) {}
  std::optional<std::string> make_fault(FaultKind kind, const pddl::PlanStep& action, bool before,
                                        std::mt19937_64& random, bool* recoverable) override;

 private:
  sim::BulletWorld& world_;
  sim::BulletRobot& robot_;
  BulletSkillExecutor& executor_;
};

}  // namespace foon
