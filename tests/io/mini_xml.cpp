#include "tests/io/mini_xml.hpp"

#include <cctype>
#include <stdexcept>

namespace sievelab::test {
namespace {

class Parser {
 public:
  explicit Parser(const std::string& s) : s_(s) {}

  XmlElement document() {
    skip_space();
    if (starts_with("<?xml")) skip_past("?>");
    for (;;) {
      skip_space();
      if (starts_with("<!--")) {
        skip_past("-->");
      } else if (starts_with("<!DOCTYPE")) {
        skip_doctype();
      } else {
        break;
      }
    }
    XmlElement root = element();
    for (skip_space(); starts_with("<!--"); skip_space()) skip_past("-->");
    if (i_ != s_.size()) fail("content after the root element");
    return root;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw std::runtime_error("malformed XML at offset " + std::to_string(i_) + ": " + what);
  }
  bool starts_with(const char* text) const { return s_.compare(i_, std::char_traits<char>::length(text), text) == 0; }
  void skip_space() {
    while (i_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[i_]))) ++i_;
  }
  void skip_past(const char* end) {
    const std::size_t at = s_.find(end, i_);
    if (at == std::string::npos) fail(std::string("no closing ") + end);
    i_ = at + std::char_traits<char>::length(end);
  }
  void skip_doctype() {
    int brackets = 0;
    for (; i_ < s_.size(); ++i_) {
      if (s_[i_] == '[') ++brackets;
      if (s_[i_] == ']') --brackets;
      if (s_[i_] == '>' && brackets == 0) {
        ++i_;
        return;
      }
    }
    fail("unterminated DOCTYPE");
  }
  void expect(char c) {
    if (i_ >= s_.size() || s_[i_] != c) fail(std::string("expected '") + c + "'");
    ++i_;
  }
  std::string name() {
    const std::size_t start = i_;
    while (i_ < s_.size() && (std::isalnum(static_cast<unsigned char>(s_[i_])) || s_[i_] == '_' || s_[i_] == ':' ||
                              s_[i_] == '-' || s_[i_] == '.'))
      ++i_;
    if (i_ == start) fail("expected a name");
    return s_.substr(start, i_ - start);
  }
  // Character data up to (not including) `stop`, with entities decoded; '<' inside is an error.
  std::string chars(char stop) {
    std::string out;
    while (i_ < s_.size() && s_[i_] != stop) {
      if (s_[i_] == '<') fail("'<' in character data");
      if (s_[i_] != '&') {
        out += s_[i_++];
        continue;
      }
      static const std::pair<const char*, char> entities[] = {
          {"&amp;", '&'}, {"&lt;", '<'}, {"&gt;", '>'}, {"&quot;", '"'}, {"&apos;", '\''}};
      bool known = false;
      for (const auto& [entity, c] : entities) {
        if (starts_with(entity)) {
          out += c;
          i_ += std::char_traits<char>::length(entity);
          known = true;
          break;
        }
      }
      if (!known) fail("unknown entity");
    }
    return out;
  }
  XmlElement element() {
    XmlElement e;
    expect('<');
    e.name = name();
    for (;;) {
      skip_space();
      if (starts_with("/>")) {
        i_ += 2;
        return e;
      }
      if (starts_with(">")) {
        ++i_;
        break;
      }
      const std::string attribute = name();
      skip_space();
      expect('=');
      skip_space();
      if (i_ >= s_.size() || (s_[i_] != '"' && s_[i_] != '\'')) fail("unquoted attribute value");
      const char quote = s_[i_++];
      std::string value = chars(quote);
      expect(quote);
      if (!e.attributes.emplace(attribute, std::move(value)).second) fail("duplicate attribute " + attribute);
    }
    for (;;) {
      if (i_ >= s_.size()) fail("unclosed <" + e.name + ">");
      if (starts_with("</")) {
        i_ += 2;
        if (name() != e.name) fail("closing tag does not match <" + e.name + ">");
        skip_space();
        expect('>');
        return e;
      }
      if (starts_with("<!--")) {
        skip_past("-->");
      } else if (starts_with("<")) {
        e.children.push_back(element());
      } else {
        e.text += chars('<');
      }
    }
  }

  const std::string& s_;
  std::size_t i_ = 0;
};

}  // namespace

std::vector<const XmlElement*> XmlElement::all(const std::string& child_name) const {
  std::vector<const XmlElement*> found;
  for (const XmlElement& child : children)
    if (child.name == child_name) found.push_back(&child);
  return found;
}

const XmlElement& XmlElement::only(const std::string& child_name) const {
  const std::vector<const XmlElement*> found = all(child_name);
  if (found.size() != 1)
    throw std::runtime_error("<" + name + "> has " + std::to_string(found.size()) + " <" + child_name + ">");
  return *found.front();
}

const std::string& XmlElement::at(const std::string& attribute) const {
  const auto it = attributes.find(attribute);
  if (it == attributes.end()) throw std::runtime_error("<" + name + "> has no attribute " + attribute);
  return it->second;
}

XmlElement parse_xml(const std::string& document) { return Parser(document).document(); }

}  // namespace sievelab::test
