#pragma once

#include <stdexcept>
#include <string>

namespace Util {

// Where in an input an error was found. Empty fields are omitted from the message.
struct SourceLocation {
  std::string file;
  int line = 0;
  std::string element;
  std::string attribute;
};

// The one error type of GranOO. what() gives "file:line: <Element> attribute 'X': message\n  hint: ...".
class Error : public std::runtime_error {
public:
  explicit Error(const std::string& message, SourceLocation where = {}, std::string hint = {});

  const std::string& Message() const { return message_; }
  const SourceLocation& Where() const { return where_; }
  const std::string& Hint() const { return hint_; }

private:
  static std::string Format(const std::string& message, const SourceLocation& where,
                            const std::string& hint);
  std::string message_;
  SourceLocation where_;
  std::string hint_;
};

} // namespace Util
