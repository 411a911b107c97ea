/** The `polywear` command line (ARCHITECTURE §4). Exit status: 0 done,
2 wrong input (nothing run), 3 run failed (finished work kept on disk). **/
#include <CLI/CLI.hpp>

#include <iostream>

#include "cli/commands.h"
#include "core/errors.h"
#include "core/paths.h"
#include "polywear/plugin.h"
#include "polywear/version.h"

int main(int argc, char** argv) {
  using namespace polywear;
  CLI::App app{"polywear " POLYWEAR_VERSION_STRING
               " — wheel polygonization (out-of-roundness) by wear simulation"};
  app.set_version_flag("--version", std::string("polywear ") + POLYWEAR_VERSION_STRING +
                                        " (plug-in ABI " + std::to_string(kAbiVersion) + ")");
  app.require_subcommand(1);
  app.fallthrough();  // global options may follow the subcommand
  app.footer(
      "Experiment types: see `polywear run --help`. Plug-ins are looked up in --plugin-path "
      "folders,\n"
      "$POLYWEAR_PLUGIN_PATH, and the plugins folder beside the executable.\n"
      "Exit status: 0 done, 2 wrong input (nothing run), 3 run failed (finished work kept).");

  GlobalOptions global;
  app.add_option("--plugin-path", global.plugin_path, "extra plug-in folder (repeatable)")
      ->type_name("DIR");
  app.add_flag("--quiet,-q", global.quiet, "no progress output");

  std::vector<Command> commands = makeCommands(app, global);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return kExitInput;
  }

  try {
    for (Command& c : commands)
      if (c.app->parsed()) return c.run();
    return kExitInput;
  } catch (const InputError& e) {
    std::cerr << "polywear: error: " << e.what() << "\n";
    return kExitInput;
  } catch (const RunError& e) {
    std::cerr << "polywear: run failed: " << e.what() << "\n";
    return kExitRun;
  } catch (const std::exception& e) {
    std::cerr << "polywear: run failed (internal error): " << e.what() << "\n";
    return kExitRun;
  }
}
