#pragma once

#include <iosfwd>
#include <sstream>
#include <string>

namespace Util {

// Line-oriented log output on stderr with a level prefix, thread-safe: each line is written
// whole, under a lock. Messages above the global threshold (default Info) are dropped.
//
//   Util::Log(Util::Logger::Level::Warning) << "time step " << dt << " s is large";
//   -> "[warning] time step 1e-06 s is large"
class Logger {
public:
  enum class Level { Error = 0, Warning = 1, Info = 2, Debug = 3 };

  // Buffers one message and writes it as one line when destroyed.
  class Line {
  public:
    explicit Line(Level level);
    ~Line();
    Line(const Line&) = delete;
    Line& operator=(const Line&) = delete;

    template <class T> Line& operator<<(const T& value) {
      if (enabled_) buffer_ << value;
      return *this;
    }

  private:
    Level level_;
    bool enabled_;
    std::ostringstream buffer_;
  };

  Logger() = delete;

  static void SetLevel(Level threshold);
  static Level GetLevel();
  static bool IsEnabled(Level level);
  // Where lines go; nullptr restores stderr. The stream must outlive its use (tests).
  static void SetSink(std::ostream* sink);
  // Writes "<prefix> text\n" when level is enabled; each line of a multi-line text is prefixed.
  static void Write(Level level, const std::string& text);

  static const char* Prefix(Level level); // "[error]", "[warning]", "[info]", "[debug]"
  // "error", "warning", "info", "debug" (case-insensitive); throws Util::Error otherwise.
  static Level ParseLevel(const std::string& name);
};

// Stream-style logging: Util::Log(Util::Logger::Level::Info) << "loaded " << n << " elements";
Logger::Line Log(Logger::Level level);

} // namespace Util
