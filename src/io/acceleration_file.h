#pragma once
/// @file Measured (or simulated) acceleration records for `ferro comfort`: a CSV
/// table of time and three accelerations whose header states the units (format in
/// docs/assessment.md §6.1). Converted to SI here; the evaluation is in assessment/.
///
/// ```
/// # car body floor, above the leading bogie (comments are free text)
/// t_s,ax_m_s2,ay_m_s2,az_m_s2
/// 0.000,0.012,-0.031,9.807
/// 0.001,0.011,-0.029,9.812
/// ```
///
/// Columns (any order, each exactly once): `t_<unit>` with unit s or ms, and `ax_<unit>`,
/// `ay_<unit>`, `az_<unit>` with unit m_s2, cm_s2 or g (g = 9.80665 m/s²). The time increases
/// strictly with a uniform step (every step within 1 % of the median step). At least 2 rows.

#include <string>
#include <string_view>

#include "common/diagnostics.h"
#include "common/eigen_types.h"

namespace ferro::io {

/// The largest accepted deviation of one time step from the median step, as a fraction of it.
inline constexpr double kAccelerationStepTolerance = 0.01;

/// An acceleration record in SI.
struct AccelerationRecord {
  std::string file{};  ///< the file it was read from.
  VecX t_s;            ///< (n) time, s.
  VecX ax_m_s2;        ///< (n) longitudinal acceleration, m/s².
  VecX ay_m_s2;        ///< (n) lateral acceleration, m/s².
  VecX az_m_s2;        ///< (n) vertical acceleration, m/s².
  double fs_hz{0.0};   ///< sampling rate 1 / (mean step), Hz.
};

/// Parses the CSV `text` (named `file` in messages). Every problem (no or unknown unit, a
/// missing, repeated or unknown column, a non-numeric cell, a time that does not increase or
/// whose step is not uniform, fewer than 2 rows) goes to `diagnostics` at file:line:column, as
/// `<file>:<line>:<col>: error: comfort.record: <what>; expected <x>, got <y>`.
/// @returns true if the record is usable; `out` then holds it.
bool ParseAccelerationRecord(std::string_view text, const std::string& file, Diagnostics* diagnostics,
                             AccelerationRecord* out);

/// Reads and parses the file at `path`; an unreadable file is reported at `path`.
bool ReadAccelerationRecord(const std::string& path, Diagnostics* diagnostics, AccelerationRecord* out);

}  // namespace ferro::io
