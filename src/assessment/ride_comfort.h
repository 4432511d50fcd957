#pragma once
/// @file Ride comfort of a car-body acceleration record: EN 12299 mean comfort N_MV (standard
/// method), continuous comfort Cc and Sperling's ride index Wz.
///
/// Input: floor accelerations a_x, a_y, a_z in m/s², uniformly sampled at f_s, in the car-body
/// frame V (x forward, y left, z up; docs/notation.md). Signs do not matter (r.m.s. values). A
/// constant offset (gravity in a measured a_z, a sensor bias) is removed by the weightings'
/// band-limiting high-pass, and starts no transient (the filters begin in the steady state of the
/// first sample).
///
/// EN 12299 standard method (docs/assessment.md §3):
/// <pre>
///   a_XW = Wd(a_x), a_YW = Wd(a_y), a_ZW = Wb(a_z)                          (frequency weighting)
///   a_i^{5s}(k) = √( (1/T) ∫ a_iW² dt  over block k of T = 5 s )            (consecutive blocks)
///   a_iP95 = 95th percentile of the 60 values a_i^{5s} of a 5 min period
///   N_MV = 6 √( a_XP95² + a_YP95² + a_ZP95² )                              (a in m/s²)
///   C_Ci(t) = √( (1/T_c) ∫_{t−T_c}^{t} a_iW² dτ ),  T_c = 5 s                (continuous comfort)
/// </pre>
/// Sperling (docs/assessment.md §3.4), per axis, with B the Sperling weighting (lateral B for x
/// and y, vertical for z), over the whole record:
/// <pre>
///   Wz = ( 2 · mean[(100 · B(a))²] )^0.15     (100 · a: the acceleration in cm/s²)
/// </pre>
/// which for a sine of amplitude A (m/s²) at f is (100 A B(f))^0.3, close (≤ 2.5 % over 1–10 Hz)
/// to Sperling's 0.896 (a³ F(f) / f)^0.1 with a = 100 A cm/s².
///
/// A record shorter than one 5 min period gives one partial period from all its 5 s blocks,
/// flagged `partial`: the standard asks for 5 min; a simulation of 18 s gives 3 blocks.

#include <array>
#include <string_view>
#include <vector>

#include "common/eigen_types.h"

namespace ferro::assessment {

/// Options of the comfort evaluation; the defaults are EN 12299's.
struct RideComfortOptions {
  double block_s{5.0};      ///< r.m.s. block T, s (> 0; rounded to whole samples).
  double period_s{300.0};   ///< evaluation period, s (a whole number of blocks ≥ 1).
  double percentile{95.0};  ///< percentile of the block values in a period, % in [0, 100].
  double cc_window_s{5.0};  ///< continuous comfort window T_c, s (> 0). UNVERIFIED: 5 s as comfpy.
  double cc_step_s{0.1};    ///< interval between Cc values, s (> 0; whole samples, ≥ 1).
};

/// One evaluation period (5 min, or the whole record if shorter).
struct ComfortPeriod {
  double t_start_s{0.0};          ///< start of the first block, s.
  double t_end_s{0.0};            ///< end of the last block, s.
  int num_blocks{0};              ///< 5 s blocks in the period (60 for a complete 5 min period).
  Vec3 a_p95_m_s2{Vec3::Zero()};  ///< a_XP95, a_YP95, a_ZP95, m/s² (0 for an axis not given).
  double n_mv{0.0};               ///< N_MV = 6 |a_p95|.
};

/// What EvaluateRideComfort computes. Axis order everywhere: x, y, z.
struct RideComfortResult {
  double fs_hz{0.0};                     ///< sampling rate, Hz.
  Eigen::Index block_samples{0};         ///< samples per r.m.s. block.
  std::array<bool, 3> has_axis{};        ///< the axes given (an absent axis counts as 0 in N_MV).
  std::vector<ComfortPeriod> periods;    ///< complete periods; one partial period if none is complete.
  bool partial{false};                   ///< periods[0] is shorter than period_s.
  int num_blocks{0};                     ///< complete 5 s blocks in the record.
  int unused_blocks{0};                  ///< blocks after the last complete period (not evaluated).
  double n_mv{0.0};                      ///< the largest N_MV of the periods.
  int n_mv_period{0};                    ///< index of that period.
  VecX block_end_t_s;                    ///< (num_blocks) end time of each block, s.
  MatX block_rms_m_s2;                   ///< (num_blocks x 3) weighted 5 s r.m.s. values, m/s².
  VecX cc_t_s;                           ///< (n_cc) end time of each continuous-comfort window, s.
  MatX cc_m_s2;                          ///< (n_cc x 3) continuous comfort C_Cx, C_Cy, C_Cz, m/s².
  Vec3 weighted_rms_m_s2{Vec3::Zero()};  ///< weighted r.m.s. over the whole record, m/s².
  Vec3 wz{Vec3::Zero()};                 ///< Sperling's Wz per axis (NaN for an axis not given).
};

/// Evaluates EN 12299 mean and continuous comfort and Sperling's Wz of one record.
/// @param fs_hz sampling rate f_s, Hz, ≥ kMinComfortSamplingRateHz (160).
/// @param t0_s time of the first sample, s (only shifts the reported times).
/// @param ax, ay, az (dim n, or 0 for an axis not measured) accelerations, m/s².
/// @throws ferro::Error if fs_hz < 160 Hz, no axis is given, the given axes differ in length,
///         the record is shorter than one block, or an option is out of range.
RideComfortResult EvaluateRideComfort(double fs_hz, double t0_s, const Eigen::Ref<const VecX>& ax,
                                      const Eigen::Ref<const VecX>& ay, const Eigen::Ref<const VecX>& az,
                                      const RideComfortOptions& options = {});

/// EN 12299's verbal scale of N_MV: "very comfortable" (< 1), "comfortable" (< 2), "medium"
/// (< 4), "uncomfortable" (< 5), "very uncomfortable" (≥ 5). UNVERIFIED (docs/assessment.md §3.3).
std::string_view ComfortScale(double n_mv);

/// Sperling's ride index of one weighted signal: (2 · mean[(100 · a_B)²])^0.15, a_B in m/s².
/// @throws ferro::Error if a_b is empty.
double SperlingIndexOfWeighted(const Eigen::Ref<const VecX>& a_b);

}  // namespace ferro::assessment
