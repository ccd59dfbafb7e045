#pragma once
// The man page and the bash completion script, generated from the command
// definitions (the CLI11 app main builds), so that neither can fall behind
// a new command or flag. Hidden commands and flags (group "") are left out.
#include <CLI/CLI.hpp>

#include <string>

namespace hopperlab {

// hopperlab.1 in roff (man(7) macros), for share/man/man1.
std::string manPage(CLI::App& app, const std::string& version);

// A bash completion script, for share/bash-completion/completions/hopperlab:
// commands, each command's flags, and file names for arguments and for the
// values of flags that take one.
std::string bashCompletion(CLI::App& app);

}  // namespace hopperlab
