#pragma once
/// @file The vehicle–track run file (YAML) of `ferro run`, `ferro critical-speed` and
/// `ferro track-server` (docs/model-format.md, "Run file"): which vehicle, contact and track,
/// and how the run goes. Every problem is reported with file:line:col, key, expected and got;
/// `--set key=value` overrides any value.
///
/// <pre>
/// name: alfa-pendular-demonstration
/// vehicle: {model: vehicle.yaml, wheelsets: [W1, W2, W3, W4], carbody: carbody}
/// contact: contact.yaml                  # a contact case file (wheelset, track, contact sections)
/// track:
///   model: track.yaml                    # a track model file (geometry, FE data, integrator)
///   run_on: [flexible, rigid]            # the track models to run, each into its own folder
///   extent: window                       # window | whole (the FE track integrated)
///   window_length: 60                    # m
///   rail_axis_depth_mm: 91.05            # top of rail to the rail's beam axis
/// run:
///   speed_kmh: 90
///   duration: 20                         # s
///   start_s: 30                          # carbody centre at t = 0, m
///   initial_lateral_offset_mm: 2
///   initial_yaw_mrad: 0
///   skip_time: 1                         # s, omitted from the plots and the hunting metrics
///   time_step: 1.0e-4                    # s, the track step and the exchange interval
///   output_every: 10                     # exchange steps per CSV row
///   vtk_every: 0                         # exchange steps per VTK frame (0: none)
///   deployment: in_process               # in_process | mapped (two programs)
/// vehicle_integrator: {method: adams, rtol: 1e-6, atol: 1e-8, max_step: 0}
/// critical_speed: {from_kmh: 100, to_kmh: 400, resolution_kmh: 5, duration: 6, lateral_offset_mm: 5}
/// stability_diagram: {from_kmh: 100, to_kmh: 300, step_kmh: 20, duration: 6, small_offset_mm: 0.5,
///                     large_offset_mm: 8}
/// </pre>

#include <string>
#include <vector>

#include "common/diagnostics.h"
#include "cosim/cosimulation.h"
#include "schema/schema.h"
#include "io/track_model_file.h"

namespace ferro::io {

using CriticalSpeedSpec = cosim::CriticalSpeedSpec;

struct RunFileSpec {
  cosim::RunSpec run{};
  CriticalSpeedSpec critical_speed{};
  cosim::StabilityDiagramSpec stability_diagram{};
  std::string description{};
  /// Where each key was written, for problems found when the named files are loaded.
  schema::SourceMap sources{};
  /// `--set vehicle.model.<key>=…`, `--set contact.<key>=…`, `--set track.model.<key>=…`: handed
  /// on to the file that key names.
  std::vector<schema::Override> vehicle_overrides{}, contact_overrides{}, track_overrides{};
};

/// The run file's schema: every key, its type, unit, range, default and meaning (schema/schema.h).
/// Files named in it are resolved against `*base_dir`.
void DeclareRunFile(schema::Archive* a, RunFileSpec* spec, const std::string* base_dir);

/// Reads and validates the run file (not the files it names).
RunFileSpec LoadRunFile(const std::string& path, const std::vector<schema::Override>& overrides,
                        Diagnostics* diagnostics);
RunFileSpec ParseRunFile(const std::string& yaml_text, const std::string& virtual_path, const std::string& base_dir,
                         const std::vector<schema::Override>& overrides, Diagnostics* diagnostics);

/// Loads the files the run names (vehicle, contact case, track) and builds the coupled model:
/// the FE track (whole, and the window when the extent is window and flexible runs are asked
/// for), the contact geometry, the track reference. Problems go to `diagnostics`.
cosim::CoupledModel BuildCoupledModel(const RunFileSpec& spec, Diagnostics* diagnostics);

/// The resolved run file (every key with its value).
std::string FormatResolvedRun(const RunFileSpec& spec);

}  // namespace ferro::io
