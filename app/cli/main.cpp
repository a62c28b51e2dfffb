// chaoreo-cli: the command-line face of core/. Every subcommand prints a human summary or,
// with --json, one JSON document on stdout (docs/cli.md); errors go to stderr. Exit codes
// (docs/cli.md): 0 done, 1 bad input or I/O, 2 bad usage (CLI11's own codes, 100-115, are
// mapped to 2 so that scripts see one table).

#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>

#include "app/cli/cli_checks.h"
#include "app/cli/commands.h"

int main(int argc, char** argv) {
  CLI::App app{"Chaoreo command line: inspect, train, vary and export dance motion"};
  app.set_version_flag("--version", std::string("chaoreo-cli ") + CHAOREO_VERSION);
  app.require_subcommand(1);
  chaoreo::cli::addInfoCommand(app);
  chaoreo::cli::addFkCommand(app);
  chaoreo::cli::addTrainCommand(app);
  chaoreo::cli::addGraphCommand(app);
  chaoreo::cli::addExportCommand(app);
  chaoreo::cli::addInterpolateCommand(app);
  chaoreo::cli::addEvalInbetweenCommand(app);
  chaoreo::cli::addVaryCommand(app);
  chaoreo::cli::addSmoothCommand(app);
  chaoreo::cli::addBeatsCommand(app);
  chaoreo::cli::addRenderVideoCommand(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::RuntimeError& e) {
    return e.get_exit_code();  // a command's own exit code (info: 1 when a file failed)
  } catch (const CLI::ParseError& e) {
    // --help and --version are "errors" with code 0; app.exit prints both kinds.
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  } catch (const chaoreo::cli::UsageError& e) {
    std::cerr << "chaoreo-cli: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "chaoreo-cli: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
