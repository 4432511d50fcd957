// ferro: the command-line program. Argument parsing only; each module's commands are in
// their own file (track_commands.cpp, ...), the work is done by io/ and the libraries.
// Exit codes: 0 ok, 1 runtime or numerical failure, 2 invalid input or usage (docs/style.md §5).

#include <iostream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "cli/commands.h"
#include "common/error.h"

int main(int argc, char** argv) {
  using namespace ferro::cli;
  CLI::App app{
      "Ferro: railway vehicle-track dynamics with a 3D finite-element flexible track.\n"
      "Model files are YAML (docs/model-format.md); results are CSV, JSON, VTK and PNG.\n"
      "Exit codes: 0 ok, 1 runtime or numerical failure, 2 invalid input or usage."};
  app.set_version_flag("--version", std::string("ferro ") + FERRO_VERSION);
  app.require_subcommand(1);

  std::vector<Command> commands;
  AddTrackCommands(app, &commands);
  AddTrackDynamicsCommands(app, &commands);
  AddMultibodyCommands(app, &commands);
  AddContactCommands(app, &commands);
  AddRunCommands(app, &commands);
  AddTrackGeometryCommands(app, &commands);
  AddComfortCommands(app, &commands);
  AddReportCommands(app, &commands);
  AddStudyCommands(app, &commands);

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
    for (const Command& c : commands)
      if (c.subcommand->parsed()) return c.run();
  } catch (const ferro::InputError& e) {
    std::cerr << e.what();
    return kExitInput;
  } catch (const ferro::NumericalError& e) {
    std::cerr << "ferro: " << e.what() << '\n';
    return kExitRuntime;
  } catch (const std::exception& e) {
    std::cerr << "ferro: error: " << e.what() << '\n';
    return kExitRuntime;
  }
  return kExitInput;
}
