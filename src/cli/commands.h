#pragma once
// The subcommands of `ferro`. Each module adds its commands with an Add…Commands function in
// its own file; main() parses and runs the one given.

#include <functional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "common/diagnostics.h"
#include "analyses/analyses.h"
#include "results/plot_scripts.h"
#include "io/track_model_file.h"
#include "track/track_model.h"
#include "track/track_spec.h"

namespace ferro::cli {

inline constexpr int kExitOk = 0;
inline constexpr int kExitRuntime = 1;
inline constexpr int kExitInput = 2;

/// A subcommand and what runs it (returns the exit code; throws InputError for bad input).
struct Command {
  CLI::App* subcommand{nullptr};
  std::function<int()> run{};
};

/// Prints the warnings recorded in `diagnostics` since its last report to stderr and throws
/// InputError with those errors (one per line) if there is any. A command reports after each
/// stage (read, build, run) with the same collection, so each item is printed once.
void ReportDiagnostics(Diagnostics* diagnostics);

using LoadedTrack = analyses::LoadedTrack;

/// Reads and validates a track model file; every input problem becomes one InputError.
LoadedTrack LoadTrack(const std::string& path, const std::vector<std::string>& sets);

/// check, track-static, export-ccx (track_commands.cpp).
void AddTrackCommands(CLI::App& app, std::vector<Command>* commands);
/// track-dynamic, track-modes, track-receptance (track_dynamics_commands.cpp).
void AddTrackDynamicsCommands(CLI::App& app, std::vector<Command>* commands);
/// mbs (multibody_commands.cpp).
void AddMultibodyCommands(CLI::App& app, std::vector<Command>* commands);
/// contact, conicity (contact_commands.cpp).
void AddContactCommands(CLI::App& app, std::vector<Command>* commands);
/// run, critical-speed, track-server (run_commands.cpp).
void AddRunCommands(CLI::App& app, std::vector<Command>* commands);
/// track-geometry (track_geometry_commands.cpp).
void AddTrackGeometryCommands(CLI::App& app, std::vector<Command>* commands);
/// comfort (comfort_commands.cpp).
void AddComfortCommands(CLI::App& app, std::vector<Command>* commands);
/// report, test-zone (report_commands.cpp).
void AddReportCommands(CLI::App& app, std::vector<Command>* commands);
/// study (study_commands.cpp): handed to the Python module.
void AddStudyCommands(CLI::App& app, std::vector<Command>* commands);

}  // namespace ferro::cli
