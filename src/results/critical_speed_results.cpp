#include "results/critical_speed_results.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "common/error.h"
#include "results/json_file.h"

namespace ferro::results {

CriticalSpeedCsvWriter::CriticalSpeedCsvWriter(const std::string& path) : out_(path) {
  FERRO_THROW_UNLESS(out_.good(), fmt::format("cannot write '{}'", path));
  out_ << "speed_kmh,track,stable,decay_rate,verdicts,amplitude_end_mm,duration_s\n";
}

void CriticalSpeedCsvWriter::Write(const std::string& track_label, const cosim::CriticalSpeedRun& run) {
  out_ << fmt::format("{:.3f},{},{},{:.6g},\"{}\",{:.6g},{:.3f}\n", 3.6 * run.speed, track_label, run.stable ? 1 : 0,
                      run.slowest_decay_rate, CriticalSpeedVerdicts(run), 1e3 * run.max_amplitude_end, run.duration)
       << std::flush;
}

std::string CriticalSpeedVerdicts(const cosim::CriticalSpeedRun& run) {
  if (!run.completed) return "stopped:" + run.failure.substr(0, 60);
  std::string out;
  for (cosim::HuntingVerdict v : run.verdicts) {
    if (!out.empty()) out += ' ';
    out += cosim::ToString(v);
  }
  return out;
}

std::string CriticalSpeedNote(const cosim::CriticalSpeedSearch& search) {
  switch (search.outcome) {
    case cosim::CriticalSpeedOutcome::kUnstableAtFrom:
      return fmt::format("hunting already at the lowest speed searched ({:.1f} km/h)", 3.6 * search.lowest_unstable);
    case cosim::CriticalSpeedOutcome::kStableToTo:
      return fmt::format("stable up to the highest speed searched ({:.1f} km/h)", 3.6 * search.highest_stable);
    case cosim::CriticalSpeedOutcome::kFound: break;
  }
  return "";
}

void WriteCriticalSpeedJson(const std::string& path,
                            const std::vector<std::pair<std::string, cosim::CriticalSpeedSearch>>& searches,
                            const cosim::CriticalSpeedSpec& spec, const std::string& failure) {
  nlohmann::json result;
  for (const auto& [label, s] : searches) {
    nlohmann::json r;
    if (s.found()) {
      r["critical_speed_kmh"] = 3.6 * s.critical_speed();
      r["highest_stable_kmh"] = 3.6 * s.highest_stable;
    } else {
      r["critical_speed_kmh"] = nullptr;
      r["note"] = CriticalSpeedNote(s);
    }
    r["runs"] = static_cast<int>(s.runs.size());
    result[label] = r;
  }
  result["method"] = fmt::format(
      "bisection over runs of up to {} s (shorter at high speed so that the run stays on the "
      "track) from a {} mm lateral offset; unstable when a wheelset's oscillation neither "
      "decays (cosim/hunting_analysis.h) nor falls below a tenth of the offset",
      spec.duration, 1e3 * spec.lateral_offset);
  // A study stopped before its end (an interrupt) holds only the track models it finished.
  result["completed"] = failure.empty();
  if (!failure.empty()) result["failure"] = failure;
  WriteJsonFile(path, result);
}

}  // namespace ferro::results
