// render-video in a chaoreo-cli built without the GUI libraries (CHAOREO_BUILD_GUI=OFF, as
// the sanitizer build is): the command exists and says why it cannot run.

#include <stdexcept>

#include "app/cli/commands.h"

namespace chaoreo::cli {

void addRenderVideoCommand(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand("render-video", "Render a clip to MP4 (needs a GUI build)");
  cmd->allow_extras();
  cmd->callback([] {
    throw std::runtime_error(
        "render-video needs OpenGL and Qt: this chaoreo-cli was built with CHAOREO_BUILD_GUI=OFF");
  });
}

}  // namespace chaoreo::cli
