#pragma once

#include "GranOO/Util/CommandLine.hpp"

#include <map>
#include <string>
#include <vector>

// The granoo subcommands besides `run` (which is Run::Main, GranOO::Run). Each takes the
// arguments after its name, writes its result on stdout and returns the exit code; errors are
// thrown as Util::Error and reported by main.
namespace App {

int InfoCommand(const std::vector<std::string>& arguments);
int DumpCommand(const std::vector<std::string>& arguments);
int ConvertCommand(const std::vector<std::string>& arguments);
int PluginsCommand(const std::vector<std::string>& arguments);
int ExportCommand(const std::vector<std::string>& arguments);
int RenderCommand(const std::vector<std::string>& arguments);

// The arguments of `granoo <command>` (Util::CommandLine: its errors name the option, suggest
// the closest one and point to `granoo <command> --help`); --help and -h are added to flags.
Util::CommandLine ParseArguments(const std::string& command,
                                 const std::vector<std::string>& arguments,
                                 std::map<std::string, int> flags, std::size_t positionals);

} // namespace App
