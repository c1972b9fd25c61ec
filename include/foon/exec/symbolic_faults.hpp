// foon::SymbolicFaults: the faults of foon/exec/fault_injection.hpp made in a
// SymbolicWorld, as changes of its atoms (SymbolicWorld::disturb):
//   slip / perturb  the held item leaves the hand and stands upright on a
//                   free cell of its size (perturb: only every other time,
//                   drawn; otherwise the grasp holds and nothing changes);
//   knock           an item standing alone on a cell, not named by the
//                   action and with nothing on it, moves to another free
//                   cell of its size;
//   block           such an item, of the cell's size and not a container
//                   (an obstacle), moves onto the free
//                   cell the action places on (the cell it leaves is one the
//                   held item can be put down on);
//   tip             an upright container standing on the table with
//                   nothing on it, not named by the action, loses
//                   (is-upright); its ingredients are gone (spilled: the
//                   fault is then not recoverable when it had any).
// Cells and items are drawn uniformly from those that qualify.
#pragma once

#include "foon/exec/fault_injection.hpp"
#include "foon/exec/symbolic_world.hpp"

namespace foon {

class SymbolicFaults : public FaultTarget {
 public:
  /// `world` must outlive this object.
  explicit SymbolicFaults(SymbolicWorld& world) : world_(world) {}
  std::optional<std::string> make_fault(FaultKind kind, const pddl::PlanStep& action, bool before,
                                        std::mt19937_64& random, bool* recoverable) override;

 private:
  SymbolicWorld& world_;
};

}  // namespace foon
