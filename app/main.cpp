// manimo: the editor when run without a subcommand, otherwise a command-line tool.
#include <cstdio>
#include <cstring>
#include <exception>
#include <new>
#include <string>

#include "app/commands.h"

namespace {
const char* const kSubcommands[] = {"info",  "convert", "generate-demo", "build",
                                    "embed", "synth",   "project",       "quantities",
                                    "solve", "strip",   "eval",          "reembed"};

bool names_subcommand(int argc, char** argv) {
  if (argc < 2) return false;
  for (const char* s : kSubcommands)
    if (std::strcmp(argv[1], s) == 0) return true;
  return std::strcmp(argv[1], "--help") == 0 || std::strcmp(argv[1], "-h") == 0 ||
         std::strcmp(argv[1], "--version") == 0;
}
}  // namespace

int main(int argc, char** argv) {
  if (!names_subcommand(argc, argv)) return manimo::app::run_editor(argc, argv);

  CLI::App cli{
      "Manimo: motion synthesis on a learned semantic space.\n"
      "Run without a subcommand to open the editor."};
  manimo::app::Action action;
  manimo::app::add_commands(cli, action);
  try {
    cli.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return cli.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return cli.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return cli.exit(e);
  } catch (const CLI::ParseError& e) {
    // Usage errors are one line, like every other error; exit code 2 tells them apart.
    std::fprintf(stderr, "manimo: %s (see 'manimo %s --help')\n", e.what(),
                 argc > 1 ? argv[1] : "");
    return 2;
  }
  // The last resort: an exception no command turned into an error is still one line.
  try {
    return action ? action() : 0;
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "manimo: out of memory (the input asks for more than this machine has)\n");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "manimo: internal error: %s\n", e.what());
  }
  return 1;
}
