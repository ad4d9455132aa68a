#include "GranOO/Util/Logger.hpp"

#include "GranOO/Util/Error.hpp"
#include "GranOO/Util/StringDistance.hpp"

#include <atomic>
#include <iostream>
#include <mutex>

namespace Util {
namespace {

// Function-local statics, so plugins may log during static initialisation.
std::atomic<int>& Threshold() {
  static std::atomic<int> threshold{static_cast<int>(Logger::Level::Info)};
  return threshold;
}

std::mutex& SinkMutex() {
  static std::mutex mutex;
  return mutex;
}

std::ostream*& Sink() {
  static std::ostream* sink = nullptr;
  return sink;
}

} // namespace

Logger::Line::Line(Level level) : level_(level), enabled_(IsEnabled(level)) {}

Logger::Line::~Line() {
  if (!enabled_) return;
  try {
    Write(level_, buffer_.str());
  } catch (...) {
    // A destructor must not throw; a failed log line is dropped.
  }
}

void Logger::SetLevel(Level threshold) { Threshold().store(static_cast<int>(threshold)); }

Logger::Level Logger::GetLevel() { return static_cast<Level>(Threshold().load()); }

bool Logger::IsEnabled(Level level) { return static_cast<int>(level) <= Threshold().load(); }

void Logger::SetSink(std::ostream* sink) {
  const std::lock_guard<std::mutex> lock(SinkMutex());
  Sink() = sink;
}

const char* Logger::Prefix(Level level) {
  switch (level) {
  case Level::Error: return "[error]";
  case Level::Warning: return "[warning]";
  case Level::Info: return "[info]";
  case Level::Debug: return "[debug]";
  }
  return "[?]";
}

void Logger::Write(Level level, const std::string& text) {
  if (!IsEnabled(level)) return;
  const std::string body =
      (!text.empty() && text.back() == '\n') ? text.substr(0, text.size() - 1) : text;
  std::string lines;
  std::size_t start = 0;
  while (true) {
    const std::size_t end = body.find('\n', start);
    lines += std::string(Prefix(level)) + ' ' + body.substr(start, end - start) + '\n';
    if (end == std::string::npos) break;
    start = end + 1;
  }
  const std::lock_guard<std::mutex> lock(SinkMutex());
  std::ostream& out = Sink() ? *Sink() : std::cerr;
  out << lines << std::flush;
}

Logger::Level Logger::ParseLevel(const std::string& name) {
  const std::string word = StringDistance::ToLower(name);
  if (word == "error") return Level::Error;
  if (word == "warning") return Level::Warning;
  if (word == "info") return Level::Info;
  if (word == "debug") return Level::Debug;
  const std::vector<std::string> known{"error", "warning", "info", "debug"};
  std::string hint = StringDistance::DidYouMean(StringDistance::ClosestNames(word, known));
  throw Error("unknown log level '" + name + "'", {},
              (hint.empty() ? std::string() : hint + ' ') + "use error, warning, info or debug");
}

Logger::Line Log(Logger::Level level) { return Logger::Line(level); }

} // namespace Util
