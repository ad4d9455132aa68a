#pragma once

#include <string>
#include <vector>

// The granoo subcommands besides `run` (which is Run::Main, GranOO::Run). Each takes the
// arguments after its name, writes its result on stdout and returns the exit code; errors are
// thrown as Util::Error and reported by main.
namespace App {

int InfoCommand(const std::vector<std::string>& arguments);
int DumpCommand(const std::vector<std::string>& arguments);
int PluginsCommand(const std::vector<std::string>& arguments);
int ExportCommand(const std::vector<std::string>& arguments);
int RenderCommand(const std::vector<std::string>& arguments);

// Throws the Util::Error for an argument the subcommand does not take, with a suggestion.
[[noreturn]] void UnknownArgument(const std::string& command, const std::string& argument,
                                  const std::vector<std::string>& options);

} // namespace App
