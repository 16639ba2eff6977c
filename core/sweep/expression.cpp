// A recursive-descent parser for the small grammar of expression.hpp:
//   sum     := product (('+' | '-') product)*
//   product := unary (('*' | '/') unary)*
//   unary   := '-' unary | power
//   power   := primary ('^' unary)?        (so -2^2 = -4 and 2^-1 = 0.5, as in most languages)
//   primary := number | name | '(' sum ')'
#include "core/sweep/expression.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

namespace sievelab::sweep {

struct Expression::Node {
  char op = 0;  // 'n' number, 'v' name, '~' negation, or the binary operator
  double number = 0;
  std::string name;
  std::shared_ptr<const Node> a, b;
};

namespace {

using NodePtr = std::shared_ptr<const Expression::Node>;

class Parser {
 public:
  Parser(const std::string& text, std::vector<std::string>& names) : s_(text), names_(names) {}

  NodePtr parse() {
    NodePtr n = sum();
    skip_space();
    if (i_ < s_.size()) fail("unexpected '" + std::string(1, s_[i_]) + "'");
    return n;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw std::invalid_argument(what + " at character " + std::to_string(i_ + 1) + " of \"" + s_ + "\"");
  }
  void skip_space() {
    while (i_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[i_]))) ++i_;
  }
  bool accept(char c) {
    skip_space();
    if (i_ < s_.size() && s_[i_] == c) {
      ++i_;
      return true;
    }
    return false;
  }
  static NodePtr binary(char op, NodePtr a, NodePtr b) {
    auto n = std::make_shared<Expression::Node>();
    n->op = op;
    n->a = std::move(a);
    n->b = std::move(b);
    return n;
  }
  NodePtr sum() {
    NodePtr n = product();
    for (;;) {
      if (accept('+')) n = binary('+', n, product());
      else if (accept('-')) n = binary('-', n, product());
      else return n;
    }
  }
  NodePtr product() {
    NodePtr n = unary();
    for (;;) {
      if (accept('*')) n = binary('*', n, unary());
      else if (accept('/')) n = binary('/', n, unary());
      else return n;
    }
  }
  NodePtr unary() {
    if (accept('-')) return binary('~', unary(), nullptr);
    NodePtr base = primary();
    if (accept('^')) return binary('^', base, unary());
    return base;
  }
  NodePtr primary() {
    skip_space();
    if (i_ >= s_.size()) fail("expected a number, a name or '('");
    if (accept('(')) {
      NodePtr n = sum();
      if (!accept(')')) fail("expected ')'");
      return n;
    }
    auto n = std::make_shared<Expression::Node>();
    const char c = s_[i_];
    if (std::isdigit(static_cast<unsigned char>(c)) || c == '.') {
      const char* begin = s_.c_str() + i_;
      char* end = nullptr;
      n->op = 'n';
      n->number = std::strtod(begin, &end);
      if (end == begin) fail("bad number");
      i_ += static_cast<std::size_t>(end - begin);
      return n;
    }
    if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') {
      const std::size_t start = i_;
      while (i_ < s_.size() && (std::isalnum(static_cast<unsigned char>(s_[i_])) || s_[i_] == '_' || s_[i_] == '.')) ++i_;
      n->op = 'v';
      n->name = s_.substr(start, i_ - start);
      if (n->name.back() == '.') fail("a name must not end with '.'");
      if (std::find(names_.begin(), names_.end(), n->name) == names_.end()) names_.push_back(n->name);
      return n;
    }
    fail("expected a number, a name or '('");
  }

  const std::string& s_;
  std::vector<std::string>& names_;
  std::size_t i_ = 0;
};

double eval(const Expression::Node& n, const std::function<double(const std::string&)>& lookup) {
  switch (n.op) {
    case 'n': return n.number;
    case 'v': return lookup(n.name);
    case '~': return -eval(*n.a, lookup);
    default: break;
  }
  const double a = eval(*n.a, lookup), b = eval(*n.b, lookup);
  switch (n.op) {
    case '+': return a + b;
    case '-': return a - b;
    case '*': return a * b;
    case '/':
      if (b == 0) throw std::domain_error("division by zero");
      return a / b;
    default: return std::pow(a, b);
  }
}

}  // namespace

Expression Expression::parse(const std::string& text) {
  Expression e;
  e.text_ = text;
  e.root_ = Parser(text, e.names_).parse();
  return e;
}

double Expression::evaluate(const std::function<double(const std::string&)>& lookup) const {
  if (!root_) throw std::logic_error("evaluating an empty expression");
  const double v = eval(*root_, lookup);
  if (!std::isfinite(v)) throw std::domain_error("the result is not a finite number");
  return v;
}

}  // namespace sievelab::sweep
