#pragma once
/// @file The ride-comfort results on disk: comfort.json (N_MV, the P95 values, Wz, the 5 s
/// r.m.s. values) and comfort_cc.csv (continuous comfort). Formats in docs/assessment.md §6.
/// These writers sit with the computation so that the CLI and a run can share them without a
/// dependency of io/ on assessment/.

#include <string>

#include "assessment/ride_comfort.h"

namespace ferro::assessment {

/// What the record was (echoed in comfort.json).
struct ComfortRecordInfo {
  std::string file{};       ///< the input file, as given.
  Eigen::Index samples{0};  ///< number of samples.
  double t0_s{0.0};         ///< time of the first sample, s.
  double duration_s{0.0};   ///< (samples − 1) / f_s, s.
};

/// Writes comfort.json at `path`. Numbers in SI (m/s², s, Hz); an axis not given is null.
/// @throws ferro::Error if the file cannot be written.
void WriteComfortJson(const std::string& path, const ComfortRecordInfo& info, const RideComfortOptions& options,
                      const RideComfortResult& result);

/// Writes comfort_cc.csv at `path`: a header `t_s,cc_x_m_s2,cc_y_m_s2,cc_z_m_s2` and one row
/// per Cc value (an axis not given is left out).
/// @throws ferro::Error if the file cannot be written.
void WriteContinuousComfortCsv(const std::string& path, const RideComfortResult& result);

}  // namespace ferro::assessment
