// [derived] expressions: the grammar's precedence and associativity against values worked out by hand,
// names looked up through the caller, and errors that say where the text goes wrong.
#include <gtest/gtest.h>

#include <map>
#include <stdexcept>

#include "core/sweep/expression.hpp"

using sievelab::sweep::Expression;

namespace {
double eval(const std::string& text, const std::map<std::string, double>& names = {}) {
  return Expression::parse(text).evaluate([&](const std::string& n) {
    const auto it = names.find(n);
    if (it == names.end()) throw std::invalid_argument("unknown " + n);
    return it->second;
  });
}
}  // namespace

TEST(SweepExpression, PrecedenceAndAssociativity) {
  EXPECT_DOUBLE_EQ(eval("1 + 2 * 3"), 7.0);
  EXPECT_DOUBLE_EQ(eval("(1 + 2) * 3"), 9.0);
  EXPECT_DOUBLE_EQ(eval("8 / 4 / 2"), 1.0);      // left to right
  EXPECT_DOUBLE_EQ(eval("2 ^ 3 ^ 2"), 512.0);    // right to left: 2^(3^2)
  EXPECT_DOUBLE_EQ(eval("-2 ^ 2"), -4.0);        // minus below power
  EXPECT_DOUBLE_EQ(eval("2 ^ -1"), 0.5);
  EXPECT_DOUBLE_EQ(eval("1 - -1"), 2.0);
  EXPECT_DOUBLE_EQ(eval("1.5e-3 * 2"), 3e-3);
}

TEST(SweepExpression, NamesAreVariablesOrDottedSceneKeys) {
  const Expression e = Expression::parse("A_over_D * classes.bed.diameter + A_over_D");
  EXPECT_EQ(e.names(), (std::vector<std::string>{"A_over_D", "classes.bed.diameter"}));
  EXPECT_DOUBLE_EQ(eval("A_over_D * classes.bed.diameter", {{"A_over_D", 0.1}, {"classes.bed.diameter", 0.0117}}),
                   0.1 * 0.0117);
}

TEST(SweepExpression, ErrorsSayWhere) {
  auto message = [](const std::string& text) -> std::string {
    try {
      Expression::parse(text);
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "(no error)";
  };
  EXPECT_EQ(message("2 *"), "expected a number, a name or '(' at character 4 of \"2 *\"");
  EXPECT_EQ(message("(1 + 2"), "expected ')' at character 7 of \"(1 + 2\"");
  EXPECT_EQ(message("a b"), "unexpected 'b' at character 3 of \"a b\"");
  EXPECT_EQ(message("x.y."), "a name must not end with '.' at character 5 of \"x.y.\"");
  EXPECT_THROW(eval("1 / (2 - 2)"), std::domain_error);
}
