#include "GranOO/Util/XmlDocument.hpp"

#include "XmlDocumentData.hpp"

#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <system_error>

namespace Util {
namespace {

SourceLocation At(const std::string& file, int line = 0, const std::string& element = {}) {
  SourceLocation where;
  where.file = file;
  where.line = line;
  where.element = element;
  return where;
}

std::string ReadFile(const std::string& path) {
  std::error_code status;
  const std::filesystem::path file(path);
  if (!std::filesystem::exists(file, status)) {
    const std::string cwd = std::filesystem::current_path(status).string();
    throw Error("input file not found", At(path),
                "check the spelling and the directory; a relative path is read from the "
                "current directory '" +
                    cwd + "'");
  }
  if (std::filesystem::is_directory(file, status))
    throw Error("is a directory, not an input file", At(path),
                "give the path of the .inp file inside it");
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in.good() && !in.eof())
    throw Error("cannot read the input file", At(path), "check its permissions");
  return text.str();
}

// A reader-friendly explanation of the tinyxml2 error codes an input author meets most.
std::string Explain(tinyxml2::XMLError code) {
  switch (code) {
  case tinyxml2::XML_ERROR_MISMATCHED_ELEMENT:
    return "an element is not closed, or closed in the wrong order";
  case tinyxml2::XML_ERROR_PARSING_ELEMENT:
    return "malformed element (a tag not ended by '>' or '/>'?)";
  case tinyxml2::XML_ERROR_PARSING_ATTRIBUTE:
    return "malformed or repeated attribute (a missing quote?)";
  case tinyxml2::XML_ERROR_EMPTY_DOCUMENT: return "the document is empty";
  case tinyxml2::XML_ERROR_PARSING_COMMENT: return "malformed comment";
  default: return "malformed XML";
  }
}

} // namespace

XmlDocument::XmlDocument(std::shared_ptr<XmlDocumentData> data) : data_(std::move(data)) {}

XmlDocument XmlDocument::Load(const std::string& path, Overrides overrides) {
  return LoadString(ReadFile(path), path, std::move(overrides));
}

XmlDocument XmlDocument::LoadString(const std::string& text, const std::string& virtualFileName,
                                    Overrides overrides) {
  auto data = std::make_shared<XmlDocumentData>();
  data->file = virtualFileName;
  data->parameters = XmlParameters(std::move(overrides));
  data->document.Parse(text.c_str(), text.size());
  CheckParsed(*data);
  DeclareParameters(data);
  NoteReferences(*data);
  return XmlDocument(std::move(data));
}

void XmlDocument::CheckParsed(const XmlDocumentData& data) {
  const tinyxml2::XMLDocument& document = data.document;
  if (document.Error())
    throw Error(Explain(document.ErrorID()), At(data.file, document.ErrorLineNum()),
                std::string("tinyxml2 says: ") + document.ErrorStr());
  const tinyxml2::XMLElement* root = document.RootElement();
  if (root == nullptr)
    throw Error("the document has no root element", At(data.file),
                "wrap the input in <GranOO> ... </GranOO>");
  if (const tinyxml2::XMLElement* second = root->NextSiblingElement())
    throw Error("a second root element <" + std::string(second->Name()) + ">",
                At(data.file, second->GetLineNum(), second->Name()),
                "an XML file has one root element; the first is <" + std::string(root->Name()) +
                    "> on line " + std::to_string(root->GetLineNum()));
}

void XmlDocument::DeclareParameters(const std::shared_ptr<XmlDocumentData>& data) {
  const XmlElement root(data, data->document.RootElement());
  for (const XmlElement& parameter : root.Children("Parameter")) {
    parameter.CheckAttributes({"Name", "Value"});
    const std::optional<std::string> name = parameter.RawAttribute("Name");
    const std::optional<std::string> value = parameter.RawAttribute("Value");
    if (!name || !value) {
      const std::string missing = name ? "Value" : "Name";
      throw Error("required attribute is missing", parameter.Where(missing),
                  "declare a parameter as <Parameter Name=\"name\" Value=\"default\"/>");
    }
    data->parameters.Declare(*name, *value, parameter.Where("Name"));
  }
}

void XmlDocument::NoteReferences(XmlDocumentData& data) {
  std::vector<const tinyxml2::XMLElement*> pending{data.document.RootElement()};
  while (!pending.empty()) {
    const tinyxml2::XMLElement* element = pending.back();
    pending.pop_back();
    for (auto* attribute = element->FirstAttribute(); attribute; attribute = attribute->Next())
      for (const std::string& name : XmlParameters::References(attribute->Value()))
        data.parameters.NoteReference(name);
    for (auto* child = element->FirstChildElement(); child; child = child->NextSiblingElement())
      pending.push_back(child);
  }
}

std::pair<std::string, std::string> XmlDocument::ParseOverride(const std::string& assignment) {
  const std::size_t equal = assignment.find('=');
  if (equal == std::string::npos || equal == 0)
    throw Error("'" + assignment + "' is not a parameter assignment", {}, "write -D name=value");
  return {assignment.substr(0, equal), assignment.substr(equal + 1)};
}

XmlElement XmlDocument::Root() const { return XmlElement(data_, data_->document.RootElement()); }

const std::string& XmlDocument::File() const { return data_->file; }

std::vector<std::string> XmlDocument::UnusedOverrides() const {
  return data_->parameters.UnusedOverrides();
}

std::map<std::string, std::string> XmlDocument::Parameters() const {
  return data_->parameters.Values();
}

} // namespace Util
