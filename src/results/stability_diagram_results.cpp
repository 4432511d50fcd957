#include "results/stability_diagram_results.h"

#include <cmath>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "common/error.h"
#include "results/json_file.h"
#include "results/critical_speed_results.h"

namespace ferro::results {
namespace {

/* km/h, or null with nothing unstable on that branch. */
nlohmann::json SpeedOrNull(double speed) {
  return std::isnan(speed) ? nlohmann::json(nullptr) : nlohmann::json(3.6 * speed);
}

/* The end amplitude in mm, null for a run that stopped (it has none). */
nlohmann::json AmplitudeOrNull(const cosim::CriticalSpeedRun& r) {
  return r.completed ? nlohmann::json(1e3 * r.max_amplitude_end) : nlohmann::json(nullptr);
}

}  // namespace

StabilityDiagramCsvWriter::StabilityDiagramCsvWriter(const std::string& path) : out_(path) {
  FERRO_THROW_UNLESS(out_.good(), fmt::format("cannot write '{}'", path));
  out_ << "speed_kmh,track,branch,initial_offset_mm,stable,decay_rate,verdicts,amplitude_end_mm,duration_s\n";
}

void StabilityDiagramCsvWriter::Write(const std::string& track_label, const cosim::CriticalSpeedRun& run,
                                      double initial_offset, const cosim::StabilityDiagramSpec& spec) {
  const std::string amplitude = run.completed ? fmt::format("{:.6g}", 1e3 * run.max_amplitude_end) : std::string();
  out_ << fmt::format("{:.3f},{},{},{:.6g},{},{:.6g},\"{}\",{},{:.3f}\n", 3.6 * run.speed, track_label,
                      initial_offset == spec.small_offset ? "small" : "large", 1e3 * initial_offset, run.stable ? 1 : 0,
                      run.slowest_decay_rate, CriticalSpeedVerdicts(run), amplitude, run.duration)
       << std::flush;
}

void WriteStabilityDiagramJson(const std::string& path,
                               const std::vector<std::pair<std::string, cosim::StabilityDiagram>>& diagrams,
                               const cosim::StabilityDiagramSpec& spec, const std::string& failure) {
  nlohmann::json result;
  for (const auto& [label, d] : diagrams) {
    nlohmann::json r;
    r["linear_critical_speed_kmh"] = SpeedOrNull(d.linear_critical_speed);
    r["nonlinear_critical_speed_kmh"] = SpeedOrNull(d.nonlinear_critical_speed);
    if (std::isnan(d.linear_critical_speed))
      r["linear_note"] = "every run from the small offset decayed: the linear critical speed is above the range";
    if (std::isnan(d.nonlinear_critical_speed))
      r["nonlinear_note"] = "every run from the large offset decayed: the nonlinear critical speed is above the range";
    nlohmann::json speeds = nlohmann::json::array(), small = nlohmann::json::array(), large = nlohmann::json::array();
    for (const cosim::StabilityDiagramPoint& p : d.points) {
      speeds.push_back(3.6 * p.speed);
      small.push_back(AmplitudeOrNull(p.from_small));
      large.push_back(AmplitudeOrNull(p.from_large));
    }
    r["speeds_kmh"] = speeds;
    r["amplitude_end_mm_from_small"] = small;
    r["amplitude_end_mm_from_large"] = large;
    result[label] = r;
  }
  result["method"] = fmt::format(
      "at every speed one run from a {} mm and one from a {} mm lateral offset, each of up to {} s (shorter at high "
      "speed so that the run stays on the track); a run is unstable when a wheelset's oscillation neither decays "
      "(cosim/hunting_analysis.h) nor falls below {} mm, or when it stopped; the critical speeds are the first grid "
      "speeds at which each branch is unstable (the true value lies between that speed and the one before)",
      1e3 * spec.small_offset, 1e3 * spec.large_offset, spec.duration, 0.1e3 * spec.small_offset);
  // A study stopped before its end (an interrupt) holds only the track models it finished.
  result["completed"] = failure.empty();
  if (!failure.empty()) result["failure"] = failure;
  WriteJsonFile(path, result);
}

}  // namespace ferro::results
