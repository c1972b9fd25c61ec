// Functional units: input object nodes -> motion node -> output object nodes.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "foon/graph/motion_node.hpp"

namespace foon {

/// Index of an object node in FoonGraph::objects().
using NodeIndex = std::size_t;

/// One appearance of an object node inside a functional unit. The motion
/// identifier (0/1 column) and any fourth column other than '!' belong to the
/// appearance, not to the shared node.
struct UnitObject {
  NodeIndex node = 0;
  bool in_motion = false;  ///< the 0|1 motion-identifier column
  std::string annotation;  ///< a fourth column other than '!' (the dataset writes numbers), else ""

  bool operator==(const UnitObject& other) const {
    return node == other.node && in_motion == other.in_motion && annotation == other.annotation;
  }
  bool operator!=(const UnitObject& other) const { return !(*this == other); }
};

/// A functional unit. Inputs and outputs are in written order.
struct FunctionalUnit {
  std::vector<UnitObject> inputs;
  MotionNode motion;
  std::vector<UnitObject> outputs;

  bool operator==(const FunctionalUnit& other) const {
    return inputs == other.inputs && motion == other.motion && outputs == other.outputs;
  }
  bool operator!=(const FunctionalUnit& other) const { return !(*this == other); }
};

}  // namespace foon
