#pragma once

#include "GranOO/Util/Error.hpp"

#include <memory>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

namespace tinyxml2 {
class XMLElement;
}

namespace Util {

struct XmlDocumentData;

// A light, copyable view of one element of an XmlDocument. It shares ownership of the parsed
// document, so it stays valid after the XmlDocument object itself is gone. Reading is const and
// not synchronised: read one document from one thread at a time.
//
// Attribute values are returned with their ${name} parameters substituted (see XmlParameters);
// every error is a Util::Error naming file, line, element and attribute.
class XmlElement {
public:
  const std::string& Name() const;
  int Line() const;
  const std::string& File() const;
  // The location of this element, or of one of its attributes (the attribute's own line when it
  // is present), for error messages.
  SourceLocation Where(const std::string& attribute = {}) const;

  std::vector<XmlElement> Children() const;
  std::vector<XmlElement> Children(const std::string& name) const;
  std::optional<XmlElement> FirstChild(const std::string& name) const;
  // The first child called name; throws naming this element and its line when there is none.
  XmlElement RequiredChild(const std::string& name) const;

  bool Has(const std::string& attribute) const;
  // The attribute names in document order.
  std::vector<std::string> AttributeNames() const;
  // The value as written, before ${...} substitution; std::nullopt when absent.
  std::optional<std::string> RawAttribute(const std::string& attribute) const;

  // Typed access for T = double, int, long, bool, std::string. The one-argument form requires
  // the attribute; the two-argument form returns defaultValue when it is absent. A value that
  // does not convert throws ("'1.e9x' is not a number").
  template <class T> T Get(const std::string& attribute) const;
  template <class T> T Get(const std::string& attribute, const T& defaultValue) const;
  std::string Get(const std::string& attribute, const char* defaultValue) const;

  // Throws for the first attribute not in declared, suggesting the closest declared names.
  void CheckAttributes(const std::vector<std::string>& declared) const;
  // Throws for the first child element whose name is not in declared, likewise.
  void CheckChildren(const std::vector<std::string>& declared) const;

  template <class T> static constexpr bool IsSupported =
      std::is_same_v<T, double> || std::is_same_v<T, int> || std::is_same_v<T, long> ||
      std::is_same_v<T, bool> || std::is_same_v<T, std::string>;

private:
  friend class XmlDocument;
  XmlElement(std::shared_ptr<const XmlDocumentData> document, const tinyxml2::XMLElement* element);

  std::string Text(const std::string& attribute) const; // required, substituted
  template <class T> T Convert(const std::string& text, const std::string& attribute) const;
  [[noreturn]] void ThrowNotA(const std::string& what, const std::string& text,
                              const std::string& attribute, const std::string& hint = {}) const;

  std::shared_ptr<const XmlDocumentData> document_;
  const tinyxml2::XMLElement* element_;
  std::string name_;
};

template <> double XmlElement::Convert<double>(const std::string&, const std::string&) const;
template <> int XmlElement::Convert<int>(const std::string&, const std::string&) const;
template <> long XmlElement::Convert<long>(const std::string&, const std::string&) const;
template <> bool XmlElement::Convert<bool>(const std::string&, const std::string&) const;
template <>
std::string XmlElement::Convert<std::string>(const std::string&, const std::string&) const;

template <class T> T XmlElement::Get(const std::string& attribute) const {
  static_assert(IsSupported<T>, "XmlElement::Get supports double, int, long, bool, std::string");
  return Convert<T>(Text(attribute), attribute);
}

template <class T> T XmlElement::Get(const std::string& attribute, const T& defaultValue) const {
  static_assert(IsSupported<T>, "XmlElement::Get supports double, int, long, bool, std::string");
  return Has(attribute) ? Convert<T>(Text(attribute), attribute) : defaultValue;
}

} // namespace Util
