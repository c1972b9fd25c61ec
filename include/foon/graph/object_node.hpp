// Object nodes of a FOON: an object type together with the states it is in.
//
// A state is a name ("chopped", "in", "contains") optionally qualified by one
// relative object written "[bottle]" or by an ingredient set written
// "{ice,vodka}". Ids are kept as written in the file (the digits after 'O'/'S').
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace foon {

/// How precisely two object nodes (or functional units) are compared.
/// These are the three levels FOON defines.
enum class IdentityLevel {
  Type,                   ///< object type only
  TypeStates,             ///< type and state names (with relative objects)
  TypeStatesIngredients,  ///< type, states and ingredient sets (the default)
};

/// One state of an object node, e.g. `in [bottle]` or `contains {ice,vodka}`.
struct ObjectState {
  std::string id;                                       ///< digits after 'S' as written
  std::string name;                                     ///< "in", "chopped", ...
  std::optional<std::string> relative_object;           ///< "[...]" if written
  std::optional<std::vector<std::string>> ingredients;  ///< "{...}" if written, in written order

  bool operator==(const ObjectState& other) const;
  bool operator!=(const ObjectState& other) const { return !(*this == other); }
};

/// An object node: type plus states. Shared by every functional unit it appears in.
struct ObjectNode {
  std::string type_id;              ///< digits after 'O' as written
  std::string type;                 ///< "drinking glass"
  std::vector<ObjectState> states;  ///< in written order
  bool is_goal = false;             ///< marked with '!' in the file

  /// Canonical identity key at the given level: two nodes are the same node
  /// exactly when their keys are equal. State order and ingredient order do not matter.
  std::string identity_key(IdentityLevel level = IdentityLevel::TypeStatesIngredients) const;

  /// True when the node has a state of this name.
  bool has_state(const std::string& state_name) const;

  /// Exact equality (including written order of states and ingredients).
  bool operator==(const ObjectNode& other) const;
  bool operator!=(const ObjectNode& other) const { return !(*this == other); }
};

/// Same node at the given identity level.
bool same_object(const ObjectNode& a, const ObjectNode& b,
                 IdentityLevel level = IdentityLevel::TypeStatesIngredients);

}  // namespace foon
