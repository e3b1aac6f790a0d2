#include "app/commands.h"

namespace manimo::app {

void add_commands(CLI::App& cli, Action& action) {
  cli.set_version_flag("--version", "manimo 0.1.0");
  cli.require_subcommand(1);
  add_info_command(cli, action);
  add_convert_command(cli, action);
  add_generate_demo_command(cli, action);
  add_build_command(cli, action);
  add_embed_command(cli, action);
  add_synth_command(cli, action);
  add_project_command(cli, action);
  add_quantities_command(cli, action);
  add_solve_command(cli, action);
  add_strip_command(cli, action);
  add_eval_command(cli, action);
  add_reembed_command(cli, action);
}

}  // namespace manimo::app
