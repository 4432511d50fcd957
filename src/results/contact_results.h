#pragma once
/// @file The runs behind `ferro contact` and `ferro conicity` and their CSV outputs. Every CSV
/// starts with the resolved case as '#' comment lines (docs/style.md §4), then a header line; SI
/// units except where the column name carries a suffix (_mm, _mrad, _deg).
///
/// contact_sweep.csv   one row per sweep step, wheel and contact (with penetration):
///   step, y_mm, yaw_mrad, z_mm, roll_mrad, wheel, contact, y_wheel_mm, y_rail_mm, x_T_mm, y_T_mm, z_T_mm,
///   contact_angle_deg, rolling_radius_mm, penetration_mm, a_mm, b_mm, N, Fx, Fy, Mz,
///   xi_x, xi_y, phi_per_m, fx_T, fy_T, fz_T, area_mm2, p_max_MPa, pressure_centre_mm
///   (y_wheel/y_rail: lateral coordinate in the wheel/rail profile frame P; x_T, y_T, z_T: contact
///   point in the track frame, x_T > 0 ahead of the axle; N, Fx, Fy in N on the wheel in the contact frame C; Mz in N m;
///   area, peak pressure and the pressure centre's lateral offset along Cy from the deepest point of
///   the patch: for normal_model kik_piotrowski the contact point columns are at the pressure centre.)
/// rolling_radius_difference.csv   y_mm, delta_r_mm, r_left_mm, r_right_mm, y_wheel_left_mm,
///   y_wheel_right_mm, y_rail_left_mm, y_rail_right_mm (rigid contact, zero yaw)
/// profiles.csv    curve, y_mm, z_mm: wheel and rail profiles in T with the wheelset centred
/// conicity.csv    amplitude_mm, tan_gamma_e, centre_mm

#include <string>

#include "io/contact_case_file.h"

namespace ferro::results {

struct ContactRunSummary {
  int steps{0};
  int contacts{0};
  double seconds{0.0};
  std::string text{};  ///< a few lines for the terminal
};

/// Runs the loaded sweep of `spec` and writes contact_sweep.csv, rolling_radius_difference.csv
/// and profiles.csv into `out_dir`. @throws NumericalError with the step that failed.
ContactRunSummary RunContactSweep(const io::ContactCaseSpec& spec, const contact::WheelsetTrackGeometry& g,
                                  const std::string& out_dir);

/// Computes Δr(y) and tan γe(ŷ) and writes rolling_radius_difference.csv and conicity.csv.
ContactRunSummary RunConicity(const io::ContactCaseSpec& spec, const contact::WheelsetTrackGeometry& g,
                              const std::string& out_dir);

}  // namespace ferro::results
