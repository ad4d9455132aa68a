#include "GranOO/Util/XmlElement.hpp"

#include "GranOO/Util/StringConversion.hpp"
#include "GranOO/Util/StringDistance.hpp"

#include "XmlDocumentData.hpp"

#include <algorithm>
#include <utility>

namespace Util {
namespace {

std::string KnownList(const std::string& kind, const std::string& owner,
                      const std::vector<std::string>& declared) {
  if (declared.empty()) return "<" + owner + "> takes no " + kind;
  return "known " + kind + " of <" + owner + ">: " + StringDistance::QuotedList(declared);
}

std::string SuggestionHint(const std::string& word, const std::string& kind,
                           const std::string& owner, const std::vector<std::string>& declared) {
  std::string hint = StringDistance::DidYouMean(StringDistance::ClosestNames(word, declared));
  if (!hint.empty()) hint += ' ';
  return hint + KnownList(kind, owner, declared);
}

bool Contains(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

} // namespace

XmlElement::XmlElement(std::shared_ptr<const XmlDocumentData> document,
                       const tinyxml2::XMLElement* element)
    : document_(std::move(document)), element_(element), name_(element->Name()) {}

const std::string& XmlElement::Name() const { return name_; }

int XmlElement::Line() const { return element_->GetLineNum(); }

const std::string& XmlElement::File() const { return document_->file; }

SourceLocation XmlElement::Where(const std::string& attribute) const {
  // An attribute written on a continuation line is reported on its own line.
  const tinyxml2::XMLAttribute* found =
      attribute.empty() ? nullptr : element_->FindAttribute(attribute.c_str());
  return SourceLocation{File(), found ? found->GetLineNum() : Line(), Name(), attribute};
}

std::vector<XmlElement> XmlElement::Children() const {
  std::vector<XmlElement> children;
  for (auto* child = element_->FirstChildElement(); child; child = child->NextSiblingElement())
    children.push_back(XmlElement(document_, child));
  return children;
}

std::vector<XmlElement> XmlElement::Children(const std::string& name) const {
  std::vector<XmlElement> children;
  for (auto* child = element_->FirstChildElement(name.c_str()); child;
       child = child->NextSiblingElement(name.c_str()))
    children.push_back(XmlElement(document_, child));
  return children;
}

std::optional<XmlElement> XmlElement::FirstChild(const std::string& name) const {
  const tinyxml2::XMLElement* child = element_->FirstChildElement(name.c_str());
  if (child == nullptr) return std::nullopt;
  return XmlElement(document_, child);
}

XmlElement XmlElement::RequiredChild(const std::string& name) const {
  std::optional<XmlElement> child = FirstChild(name);
  if (!child)
    throw Error("missing required child element <" + name + ">", Where(),
                "add <" + name + " .../> inside <" + Name() + "> (line " + std::to_string(Line()) +
                    ")");
  return *child;
}

bool XmlElement::Has(const std::string& attribute) const {
  return element_->FindAttribute(attribute.c_str()) != nullptr;
}

std::vector<std::string> XmlElement::AttributeNames() const {
  std::vector<std::string> names;
  for (auto* attribute = element_->FirstAttribute(); attribute; attribute = attribute->Next())
    names.emplace_back(attribute->Name());
  return names;
}

std::optional<std::string> XmlElement::RawAttribute(const std::string& attribute) const {
  const char* value = element_->Attribute(attribute.c_str());
  if (value == nullptr) return std::nullopt;
  return std::string(value);
}

std::string XmlElement::Text(const std::string& attribute) const {
  const std::optional<std::string> raw = RawAttribute(attribute);
  if (!raw)
    throw Error("required attribute is missing", Where(attribute),
                "add " + attribute + "=\"...\" to <" + Name() + "> on line " +
                    std::to_string(Line()));
  return document_->parameters.Substitute(*raw, Where(attribute));
}

std::string XmlElement::Get(const std::string& attribute, const char* defaultValue) const {
  return Get<std::string>(attribute, std::string(defaultValue));
}

void XmlElement::ThrowNotA(const std::string& what, const std::string& text,
                           const std::string& attribute, const std::string& hint) const {
  throw Error("'" + text + "' is not " + what, Where(attribute), hint);
}

template <>
double XmlElement::Convert<double>(const std::string& text, const std::string& attribute) const {
  const std::optional<double> value = StringConversion::ToDouble(text);
  if (!value) ThrowNotA("a number", text, attribute, "write a finite number such as 1e9 or 0.25");
  return *value;
}

template <>
int XmlElement::Convert<int>(const std::string& text, const std::string& attribute) const {
  const std::optional<int> value = StringConversion::ToInt(text);
  if (!value) ThrowNotA("an integer", text, attribute, "write a whole number such as 100");
  return *value;
}

template <>
long XmlElement::Convert<long>(const std::string& text, const std::string& attribute) const {
  const std::optional<long> value = StringConversion::ToLong(text);
  if (!value) ThrowNotA("an integer", text, attribute, "write a whole number such as 100");
  return *value;
}

template <>
bool XmlElement::Convert<bool>(const std::string& text, const std::string& attribute) const {
  const std::optional<bool> value = StringConversion::ToBool(text);
  if (!value) ThrowNotA("a boolean", text, attribute, "write yes/no, true/false or 1/0");
  return *value;
}

template <>
std::string XmlElement::Convert<std::string>(const std::string& text, const std::string&) const {
  return text;
}

void XmlElement::CheckAttributes(const std::vector<std::string>& declared) const {
  for (const std::string& attribute : AttributeNames()) {
    if (Contains(declared, attribute)) continue;
    throw Error("unknown attribute", Where(attribute),
                SuggestionHint(attribute, "attributes", Name(), declared));
  }
}

void XmlElement::CheckChildren(const std::vector<std::string>& declared) const {
  for (const XmlElement& child : Children()) {
    if (Contains(declared, child.Name())) continue;
    throw Error("unknown element <" + child.Name() + "> inside <" + Name() + ">", child.Where(),
                SuggestionHint(child.Name(), "child elements", Name(), declared));
  }
}

} // namespace Util
