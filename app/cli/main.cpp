// chaoreo-cli: the command-line face of core/. Every subcommand prints a human summary or,
// with --json, one JSON document on stdout (docs/cli.md); errors go to stderr, exit code 1.

#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>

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
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const std::exception& e) {
    std::cerr << "chaoreo-cli: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
