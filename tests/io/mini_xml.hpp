#pragma once
// A small XML reader for the tests (no dependency on libxml2): it accepts a prolog (<?...?>, <!DOCTYPE ...>,
// comments) and one root element, checks that tags balance and attributes are quoted, decodes the five
// predefined entities, and throws std::runtime_error at the first thing that is not well-formed.
#include <map>
#include <string>
#include <vector>

namespace sievelab::test {

struct XmlElement {
  std::string name;
  std::map<std::string, std::string> attributes;
  std::string text;  // the character data directly inside, concatenated
  std::vector<XmlElement> children;

  // Children with this name, in document order.
  std::vector<const XmlElement*> all(const std::string& child_name) const;
  // The one child with this name; throws unless there is exactly one.
  const XmlElement& only(const std::string& child_name) const;
  // An attribute's value; throws when it is missing.
  const std::string& at(const std::string& attribute) const;
};

XmlElement parse_xml(const std::string& document);

}  // namespace sievelab::test
