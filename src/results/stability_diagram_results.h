#pragma once
/// @file Result files of the stability diagram (cosim/stability_diagram.h), in km/h and mm as
/// scripts/plot_stability_diagram.py reads them:
///  - stability_diagram.csv, one row per run, written as the runs go (flushed: an interrupted
///    diagram keeps its rows): speed_kmh, track, branch (small | large), initial_offset_mm,
///    stable (0/1), decay_rate (the slowest σ, 1/s), verdicts (as critical_speed.csv),
///    amplitude_end_mm (the largest over the wheelsets at the run's end; empty when the run
///    stopped), duration_s;
///  - stability_diagram.json, per track label: linear_critical_speed_kmh and
///    nonlinear_critical_speed_kmh (null with a note when no run of that branch was unstable),
///    the speeds and both branches' end amplitudes; and the method.

#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "cosim/stability_diagram.h"

namespace ferro::results {

/// stability_diagram.csv.
class StabilityDiagramCsvWriter {
 public:
  /// Writes the header. @throws ferro::Error if the file cannot be opened.
  explicit StabilityDiagramCsvWriter(const std::string& path);
  /// Appends the row of one run on track model `track_label`, started from `initial_offset` (m)
  /// of the diagram `spec` (which names the branch).
  void Write(const std::string& track_label, const cosim::CriticalSpeedRun& run, double initial_offset,
             const cosim::StabilityDiagramSpec& spec);

 private:
  std::ofstream out_;
};

/// Writes stability_diagram.json: one entry per (track label, diagram), and how they were made.
/// `failure` (a study stopped before its end: "completed": false with it).
/// @throws ferro::Error if the file cannot be written.
void WriteStabilityDiagramJson(const std::string& path,
                               const std::vector<std::pair<std::string, cosim::StabilityDiagram>>& diagrams,
                               const cosim::StabilityDiagramSpec& spec, const std::string& failure = "");

}  // namespace ferro::results
