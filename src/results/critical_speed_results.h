#pragma once
/// @file Result files of the critical-speed search (cosim/critical_speed.h; docs/cosim.md §6),
/// in km/h and mm as scripts/plot_critical_speed.py reads them:
///  - critical_speed.csv, one row per run, written as the search goes (flushed: an interrupted
///    search keeps its rows): speed_kmh, track, stable (0/1), decay_rate (the slowest σ, 1/s),
///    verdicts (every wheelset's, front to back, space-separated, or "stopped:<why>"),
///    amplitude_end_mm (the largest), duration_s;
///  - critical_speed.json, per track label: critical_speed_kmh (null when none was found, with
///    a note saying why), highest_stable_kmh (when found), runs; and the method.

#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "cosim/critical_speed.h"

namespace ferro::results {

/// critical_speed.csv.
class CriticalSpeedCsvWriter {
 public:
  /// Writes the header. @throws ferro::Error if the file cannot be opened.
  explicit CriticalSpeedCsvWriter(const std::string& path);
  /// Appends the row of one run on track model `track_label` ("flexible" or "rigid").
  void Write(const std::string& track_label, const cosim::CriticalSpeedRun& run);

 private:
  std::ofstream out_;
};

/// The verdicts column of a run: every wheelset's verdict, space-separated, or "stopped:" and the
/// first 60 characters of the failure when the run stopped.
std::string CriticalSpeedVerdicts(const cosim::CriticalSpeedRun& run);

/// Why no critical speed was found, in km/h ("hunting already at the lowest speed searched
/// (100.0 km/h)"); empty when found.
std::string CriticalSpeedNote(const cosim::CriticalSpeedSearch& search);

/// Writes critical_speed.json: one entry per (track label, search), and how they were made.
/// `failure` (a study stopped before its end: "completed": false with it).
/// @throws ferro::Error if the file cannot be written.
void WriteCriticalSpeedJson(const std::string& path,
                            const std::vector<std::pair<std::string, cosim::CriticalSpeedSearch>>& searches,
                            const cosim::CriticalSpeedSpec& spec, const std::string& failure = "");

}  // namespace ferro::results
