// libFuzzer target: the manimo argument parser. The input is an argument vector split at
// NUL bytes; every subcommand's options are parsed as `manimo` parses them (CLI11 and the
// --at parser). Any vector must parse or give a usage error; no action is run, so nothing
// is read or written.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "app/cli_support.h"
#include "app/commands.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::vector<std::string> args{"manimo"};
  std::string current;
  for (std::size_t i = 0; i < size && args.size() < 64; ++i) {
    if (data[i] == 0) {
      args.push_back(current);
      current.clear();
    } else {
      current += static_cast<char>(data[i]);
    }
  }
  if (!current.empty() && args.size() < 64) args.push_back(current);
  for (const std::string& a : args) (void)manimo::app::parse_point(a);

  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  CLI::App cli{"manimo"};
  manimo::app::Action action;
  manimo::app::add_commands(cli, action);
  try {
    cli.parse(static_cast<int>(argv.size()), argv.data());
  } catch (const CLI::ParseError&) {  // usage errors, --help and --version
  }
  return 0;
}
