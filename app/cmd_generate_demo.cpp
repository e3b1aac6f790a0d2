// `manimo generate-demo DIR`: writes the built-in demo library (see core/demo/demo_library.h).
#include <cstdio>
#include <memory>

#include "app/commands.h"
#include "core/base/utf8.h"
#include "core/demo/demo_library.h"

namespace manimo::app {

void add_generate_demo_command(CLI::App& cli, Action& action) {
  auto dir = std::make_shared<std::string>();
  CLI::App* sub = cli.add_subcommand(
      "generate-demo",
      "Write the built-in demo library to DIR: 9 grabs, 12 walks, 9 step-overs (BVH, each "
      "with a JSON sidecar of its parameters), DIR/library.json, DIR/README.md and the three "
      "spaces prebuilt from them in DIR/spaces/");
  sub->add_option("DIR", *dir, "output directory (created if needed)")->required();
  sub->callback([&action, dir] {
    action = [dir] {
      const Result<DemoLibraryReport> r = write_demo_library(*dir);
      if (!r) {
        std::fprintf(stderr, "%s\n", r.error().c_str());
        return 1;
      }
      std::printf("wrote %d clips and %d spaces (%d files, %zu bytes) to %s\n", r->clip_count,
                  r->space_count, r->file_count, r->byte_count,
                  utf8_replacing_invalid(*dir).c_str());
      return 0;
    };
  });
}

}  // namespace manimo::app
