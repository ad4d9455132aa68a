#pragma once

#include "GranOO/Util/XmlElement.hpp"

#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace Util {

struct XmlDocumentData;

// A parsed XML input file (thesis §2.7, Appendix B) with ${name} parameters.
//
// Parameters: any attribute value may contain ${name}. Its value is the override given at load
// time (the command line's -D name=value) if any, else the default declared by a
// <Parameter Name="name" Value="..."/> element that is a direct child of the root element.
// Substitution happens when an attribute is read, so errors keep the exact line. A <Parameter>
// deeper in the tree is an ordinary element. Parameter values are literal (not re-scanned).
//
// Movable, not copyable; XmlElement views keep the parsed data alive on their own.
class XmlDocument {
public:
  using Overrides = std::map<std::string, std::string>;

  // Reads and parses the file at path. Throws Util::Error for a missing or unreadable file (with
  // a hint), for malformed XML (file, line reported by tinyxml2 and its message), for a document
  // without exactly one root element and for malformed <Parameter> declarations.
  static XmlDocument Load(const std::string& path, Overrides overrides = {});
  // The same from text in memory; virtualFileName is what error messages call the file.
  static XmlDocument LoadString(const std::string& text, const std::string& virtualFileName,
                                Overrides overrides = {});
  // Splits a -D argument "name=value" (value may be empty or contain '='); throws without '='.
  static std::pair<std::string, std::string> ParseOverride(const std::string& assignment);

  XmlElement Root() const;
  const std::string& File() const;
  // The -D overrides naming a parameter that is neither declared in the file nor used in it.
  std::vector<std::string> UnusedOverrides() const;
  // The value of every known parameter, overrides applied, sorted by name.
  std::map<std::string, std::string> Parameters() const;

private:
  explicit XmlDocument(std::shared_ptr<XmlDocumentData> data);
  static void CheckParsed(const XmlDocumentData& data);
  static void DeclareParameters(const std::shared_ptr<XmlDocumentData>& data);
  static void NoteReferences(XmlDocumentData& data);

  std::shared_ptr<XmlDocumentData> data_;
};

} // namespace Util
