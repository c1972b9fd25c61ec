// Universal FOON: many subgraphs merged into one network.
//
// Duplicate object nodes (same type, states, ingredients) become one node and
// duplicate functional units (same motion, same input and output nodes) one
// unit. The result does not depend on the order of the inputs: units are put in
// a canonical order, and of duplicates the representative with the smallest
// written text is kept. Sources are the sorted union. Node indices follow the
// first appearance in the sorted units; nodes that belong to no unit are not
// carried over. Throws foon::InputError if a graph holds values the FOON format
// cannot write (see foon_writer.hpp), unless the caller collects the units left
// out (second overload): then such a unit is left out and the rest is merged.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "foon/graph/foon_graph.hpp"

namespace foon {

FoonGraph merge_universal(const std::vector<FoonGraph>& graphs);

/// A functional unit merge_universal left out because it cannot be written.
struct MergeUnitLeftOut {
  std::size_t graph = 0;  ///< index into `graphs`
  std::size_t unit = 0;   ///< index into that graph's units()
  std::string reason;     ///< the writer's foon::InputError message
};

/// As above; a unit the FOON format cannot write is appended to `left_out`
/// instead of throwing (null `left_out`: throw as above). Units left out do not
/// depend on the order of `graphs`, so the result does not either.
FoonGraph merge_universal(const std::vector<FoonGraph>& graphs,
                          std::vector<MergeUnitLeftOut>* left_out);

}  // namespace foon
