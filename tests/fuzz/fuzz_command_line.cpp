// libFuzzer target: the command lines of granoo run, cooker (cylinder, box) and
// granoo-calibrate, parsed and converted as the programs do before they read a file or start
// a run. The input's first byte chooses the program (modulo 3: granoo run, cooker,
// granoo-calibrate), the rest is its arguments separated by newlines.
#include "CalibrateArguments.hpp"
#include "CookerArguments.hpp"

#include "GranOO/Run/RunCommand.hpp"

#include <exception>
#include <string>
#include <vector>

namespace {

template <class F>
void Refusing(F f) {
  try {
    f();
  } catch (const std::exception&) {
  }
}

void CookerCommand(int argc, char* argv[]) {
  const std::string command = argc > 1 ? argv[1] : "";
  const Util::CommandLine a("cooker", CookerFlags(), argc, argv, 2);
  if (command == "cylinder" || command == "box") (void)ParseCook(command, a);
  else (void)CookerCount(a);
}

void CalibrateCommand(int argc, char* argv[]) {
  const Util::CommandLine a = Calibrate::ParseArguments(argc, argv);
  Refusing([&] { (void)Calibrate::TargetsOf(a); });
  Refusing([&] { (void)Calibrate::SettingsOf(a, 2); });
  Refusing([&] { (void)Calibrate::EndsOf(a); });
  Refusing([&] { (void)Calibrate::OutOf(a); });
  Refusing([&] { (void)Calibrate::MeasuredOf(a); });
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  std::vector<std::string> arguments{"program"};
  const std::string text(reinterpret_cast<const char*>(data) + 1, size - 1);
  std::size_t start = 0;
  for (std::size_t end; (end = text.find('\n', start)) != std::string::npos; start = end + 1)
    arguments.push_back(text.substr(start, end - start));
  arguments.push_back(text.substr(start));
  std::vector<char*> argv;
  for (std::string& a : arguments) argv.push_back(a.data());
  argv.push_back(nullptr);
  const int argc = static_cast<int>(arguments.size());
  Refusing([&] {
    switch (data[0] % 3) {
    case 0: (void)Run::Parse(argc, argv.data()); break;
    case 1: CookerCommand(argc, argv.data()); break;
    default: CalibrateCommand(argc, argv.data());
    }
  });
  return 0;
}
