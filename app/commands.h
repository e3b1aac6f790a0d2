// The manimo command line: one registration function per subcommand, each in its own file
// (app/cmd_NAME.cpp). main.cpp dispatches to the editor when no subcommand is named.
#pragma once
#include <CLI/CLI.hpp>
#include <functional>
#include <string>

namespace manimo::app {

// A subcommand's action returns the process exit code.
using Action = std::function<int()>;

// All the subcommands below, the --version flag and "exactly one subcommand"
// (app/cli_commands.cpp; main and the command-line fuzzer share it).
void add_commands(CLI::App& cli, Action& action);

// Each adds its subcommand to `cli` and sets `action` when it is parsed (app/cmd_NAME.cpp).
void add_info_command(CLI::App& cli, Action& action);           // info (BVH and space files)
void add_convert_command(CLI::App& cli, Action& action);        // convert
void add_generate_demo_command(CLI::App& cli, Action& action);  // generate-demo
void add_build_command(CLI::App& cli, Action& action);          // build
void add_embed_command(CLI::App& cli, Action& action);          // embed
void add_synth_command(CLI::App& cli, Action& action);          // synth
void add_project_command(CLI::App& cli, Action& action);        // project
void add_quantities_command(CLI::App& cli, Action& action);     // quantities
void add_solve_command(CLI::App& cli, Action& action);          // solve
void add_strip_command(CLI::App& cli, Action& action);          // strip
void add_eval_command(CLI::App& cli, Action& action);           // eval
void add_reembed_command(CLI::App& cli, Action& action);        // reembed

// The editor (`manimo`, `manimo SPACE`, `manimo FILES/FOLDERS...`); returns the exit code.
int run_editor(int argc, char** argv);

}  // namespace manimo::app
