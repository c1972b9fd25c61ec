// check_micro_vocabulary: every word code uses is declared by the micro domain.
#include "foon/planning/micro_vocabulary.hpp"

#include <algorithm>
#include <string>

#include "foon/error.hpp"

namespace foon::micro {
namespace {

struct PredicateWord {
  const char* name;
  std::size_t arity;
};

constexpr PredicateWord kPredicates[] = {
    {kOn, 2},        {kUnder, 2},   {kIn, 2},        {kOnTable, 1}, {kClutterFree, 1},
    {kIsUpright, 1}, {kIsMixed, 1}, {kContainer, 1}, {kShaker, 1},  {kBoard, 1},
    {kCutter, 1},    {kStirrer, 1}, {kFood, 1},
};

std::string schema_text(const char* name, std::size_t arity) {
  std::string out = std::string("(") + name;
  for (std::size_t i = 0; i < arity; ++i) out += " ?" + std::string(1, static_cast<char>('a' + i));
  return out + ")";
}

}  // namespace

void check_micro_vocabulary(const pddl::Domain& domain) {
  const std::string which = "the micro domain '" + domain.name + "' ";
  for (const char* constant : {kHand, kAir}) {
    const bool declared = std::any_of(domain.constants.begin(), domain.constants.end(),
                                      [&](const pddl::TypedName& c) { return c.name == constant; });
    if (!declared) throw InputError(which + "lacks the constant '" + constant + "'");
  }
  for (const PredicateWord& word : kPredicates) {
    const auto schema =
        std::find_if(domain.predicates.begin(), domain.predicates.end(),
                     [&](const pddl::PredicateSchema& p) { return p.name == word.name; });
    if (schema == domain.predicates.end())
      throw InputError(which + "lacks the predicate " + schema_text(word.name, word.arity));
    if (schema->parameters.size() != word.arity)
      throw InputError(which + "declares the predicate '" + word.name + "' with " +
                       std::to_string(schema->parameters.size()) + " parameters, not " +
                       std::to_string(word.arity));
  }
  const bool ingredient =
      std::any_of(domain.types.begin(), domain.types.end(),
                  [](const pddl::TypedName& t) { return t.name == kIngredientType; });
  if (!ingredient)
    throw InputError(which + "lacks the type '" + std::string(kIngredientType) + "'");
}

}  // namespace foon::micro
