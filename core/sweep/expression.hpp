#pragma once
// Arithmetic expressions of [derived] sweep keys: numbers, names (a variable such as A_over_D, or a dotted
// scene key such as classes.bed.diameter), + - * / ^ (power, right-associative), unary minus and
// parentheses. Parsed once, evaluated per case with a function that looks names up.
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace sievelab::sweep {

class Expression {
 public:
  Expression() = default;
  // Throws std::invalid_argument saying what is wrong and at which character.
  static Expression parse(const std::string& text);

  // Every name the expression uses, in order of first use.
  const std::vector<std::string>& names() const { return names_; }
  const std::string& text() const { return text_; }

  // `lookup` returns a name's value (it throws for a name it does not know). Division by zero and other
  // non-finite results throw std::domain_error.
  double evaluate(const std::function<double(const std::string&)>& lookup) const;

  struct Node;

 private:
  std::shared_ptr<const Node> root_;
  std::vector<std::string> names_;
  std::string text_;
};

}  // namespace sievelab::sweep
