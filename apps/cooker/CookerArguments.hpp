#pragma once

// The cooker's command line: its options and their conversion to CookOptions, checked before
// anything is cooked (shared by the cooker and its command-line fuzz target, tests/fuzz).
#include "CookOptions.hpp"

#include "GranOO/Util/CommandLine.hpp"

#include <map>
#include <string>

// Every option of every command with its number of values; each command allows its own.
const std::map<std::string, int>& CookerFlags();

// The --count the machine's memory can cook (Util::Error otherwise).
int CookerCount(const Util::CommandLine& a);

// The options of `cooker cylinder` (shape "cylinder") or `cooker box`, checked.
CookOptions ParseCook(const std::string& shape, const Util::CommandLine& a);
