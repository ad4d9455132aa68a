#pragma once

#include "GranOO/Util/XmlParameters.hpp"

#include <tinyxml2.h>

#include <string>

namespace Util {

// What an XmlDocument and all its XmlElement views share (private to libUtil).
struct XmlDocumentData {
  tinyxml2::XMLDocument document;
  std::string file;
  XmlParameters parameters;
};

} // namespace Util
