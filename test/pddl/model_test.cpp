// Tests of the PDDL model: condition factories and equality.
#include "foon/pddl/model.hpp"

#include <gtest/gtest.h>

namespace {

using foon::pddl::Atom;
using foon::pddl::Condition;
using Kind = foon::pddl::Condition::Kind;

TEST(PddlModel, FactoriesSetKindAndParts) {
  const Condition t = Condition::make_true();
  EXPECT_EQ(t.kind, Kind::True);
  EXPECT_TRUE(t.children.empty());

  const Condition a = Condition::make_atom(Atom{"on", {"a", "b"}});
  EXPECT_EQ(a.kind, Kind::Atom);
  EXPECT_EQ(a.atom, (Atom{"on", {"a", "b"}}));

  const Condition e = Condition::make_equals("?x", "table");
  EXPECT_EQ(e.kind, Kind::Equals);
  EXPECT_EQ(e.atom.args, (std::vector<std::string>{"?x", "table"}));

  const Condition n = Condition::make_not(a);
  EXPECT_EQ(n.kind, Kind::Not);
  ASSERT_EQ(n.children.size(), 1u);
  EXPECT_EQ(n.children[0], a);

  const Condition c = Condition::make_and({a, e});
  EXPECT_EQ(c.kind, Kind::And);
  EXPECT_EQ(c.children, (std::vector<Condition>{a, e}));

  const Condition o = Condition::make_or({a, n});
  EXPECT_EQ(o.kind, Kind::Or);
  EXPECT_EQ(o.children.size(), 2u);

  const Condition x = Condition::make_exists({{"?y", "loc"}}, a);
  EXPECT_EQ(x.kind, Kind::Exists);
  EXPECT_EQ(x.variables, (std::vector<foon::pddl::TypedName>{{"?y", "loc"}}));
  ASSERT_EQ(x.children.size(), 1u);
  EXPECT_EQ(x.children[0], a);
}

TEST(PddlModel, Equality) {
  const Condition a = Condition::make_atom(Atom{"p", {"x"}});
  const Condition b = Condition::make_atom(Atom{"p", {"y"}});
  EXPECT_EQ(a, Condition::make_atom(Atom{"p", {"x"}}));
  EXPECT_NE(a, b);
  EXPECT_NE(Condition::make_and({a}), Condition::make_or({a}));
  EXPECT_NE(Condition::make_and({a}), Condition::make_and({a, b}));
  EXPECT_EQ(Condition::make_and({a, b}), Condition::make_and({a, b}));
  EXPECT_NE(Condition::make_and({a, b}), Condition::make_and({b, a}));  // order matters
  EXPECT_NE(Condition::make_true(), Condition::make_and({}));           // different kinds
  EXPECT_EQ(Condition::make_equals("a", "b"), Condition::make_equals("a", "b"));
  EXPECT_NE(Condition::make_equals("a", "b"), Condition::make_equals("b", "a"));
  EXPECT_NE(Condition::make_exists({{"?v", "t"}}, a), Condition::make_exists({{"?v", "u"}}, a));
  EXPECT_EQ(Condition::make_not(a), Condition::make_not(a));
  EXPECT_NE(Condition::make_not(a), Condition::make_not(b));

  // Fields a kind does not use do not count.
  Condition t1 = Condition::make_true();
  t1.atom = Atom{"ignored", {}};
  EXPECT_EQ(t1, Condition::make_true());

  foon::pddl::Problem p1;
  p1.goal = a;
  foon::pddl::Problem p2 = p1;
  EXPECT_EQ(p1, p2);
  p2.goal = b;
  EXPECT_NE(p1, p2);
}

}  // namespace
