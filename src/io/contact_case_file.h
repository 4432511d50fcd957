#pragma once
/// @file The wheel–rail contact case file (YAML) of `ferro contact` and `ferro conicity`:
/// parsing with file:line:col diagnostics, `--set` overrides, profile loading and the resolved
/// echo. The format is documented key by key in docs/model-format.md (contact case file).
///
/// <pre>
/// wheelset:
///   back_to_back_mm: 1360                   # flange-back distance, > 0
///   wheels:
///     left:  {profile: FILE, format: auto, nominal_radius_mm: 460, flange_back_mm: -70, mirror_y: false,
///             smoothing_mm: 0}                # flange_back_mm: y_P of the flange back, or auto
///     right: {...}                          # optional: a copy of left
/// track:
///   gauge_mm: 1435                          # between the gauge points, > 0
///   gauge_depth_mm: 14                      # gauge point below the top of rail, > 0
///   rails:
///     left:  {profile: FILE, format: auto, inclination: "1:40", mirror_y: false, smoothing_mm: 0}
///     right: {...}                          # optional: a copy of left
/// contact:
///   wheel_material: {E: 2.1e11, nu: 0.28}   # Pa, [0, 0.5)
///   rail_material:  {E: 2.1e11, nu: 0.28}   # optional: as the wheel
///   normal_damping: lankarani_nikravesh     # none | lankarani_nikravesh | hunt_crossley | flores | gonthier
///   restitution: 0.9                        # (0, 1]
///   min_impact_velocity: 1.0                # m/s, > 0
///   normal_model: hertz                     # hertz | kik_piotrowski
///   kik_piotrowski: {epsilon: 0.55, strips: 48}
///   creep_model: fastsim                    # kalker_linear | shen_hedrick_elkins | polach | fastsim
///   friction: 0.3                           # ≥ 0
///   polach: {k_a: 1, k_s: 0.4, A: 0.4, B: 0.6, spin: true}
///   fastsim: {nx: 20, ny: 20}
/// sweep:                                    # ferro contact
///   wheel_load: 10000                       # N per wheel, > 0
///   speed: 2                                # m/s, > 0
///   lateral_mm: {from: 0, to: 10, step: 0.5}
///   yaw_mrad: {from: 0, to: 24}             # spread linearly over the lateral steps
/// conicity:                                 # ferro conicity
///   lateral_range_mm: 12                    # Δr(y) on [−range, range]
///   lateral_step_mm: 0.1
///   amplitudes_mm: {from: 0.5, to: 10, step: 0.5}
/// </pre>
/// Relative profile paths are resolved against the case file's folder. `format`: auto | csv |
/// en15302 | simpack (contact/profile_reader.h). `inclination`: "1:n", a number in rad, or 0
/// for profiles that are already inclined.

#include <string>
#include <vector>

#include "common/diagnostics.h"
#include "contact/wheel_rail_contact.h"
#include "schema/schema.h"
#include "io/track_model_file.h"

namespace ferro::io {

struct ContactSweepSpec {
  double wheel_load{10e3};                                            ///< N, > 0
  double speed{2.0};                                                  ///< m/s, > 0
  double lateral_from{0.0}, lateral_to{10e-3}, lateral_step{0.5e-3};  ///< m
  double yaw_from{0.0}, yaw_to{0.0};                                  ///< rad, spread linearly over the lateral steps
  std::vector<double> Lateral() const;
  double YawAt(int step, int n_steps) const;
};

struct ConicitySpec {
  double lateral_range{12e-3};                                                 ///< m, > 0
  double lateral_step{0.1e-3};                                                 ///< m, > 0
  double amplitude_from{0.5e-3}, amplitude_to{10e-3}, amplitude_step{0.5e-3};  ///< m
};

struct ContactCaseSpec {
  contact::WheelsetTrackSetup setup{};
  contact::ContactModelParameters parameters{};
  ContactSweepSpec sweep{};
  ConicitySpec conicity{};
  std::string file{};
  /* For the echo: the profile files and options as given. */
  struct ProfileRef {
    std::string path{};
    std::string format{"auto"};
    bool mirror_y{false};
    double smoothing{0.0};
    double inclination{0.0};
    /// Wheels: y of the tape circle in the file's own frame (after its format's conversion and
    /// mirror_y), m;
    /// the points are shifted by −tape_circle_y so that it becomes the origin of frame P.
    double tape_circle_y{0.0};
  };
  std::array<ProfileRef, 2> wheel_refs{}, rail_refs{};
  /* Whether the file gives the right side and the rail material (else they copy the left / wheel). */
  bool right_wheel_given{false}, right_rail_given{false}, rail_material_given{false};
};

/// Reads and validates the case file at `path` with `overrides`; profiles are loaded and
/// validated too. Every problem goes to `diagnostics`.
ContactCaseSpec LoadContactCase(const std::string& path, const std::vector<schema::Override>& overrides,
                                Diagnostics* diagnostics);

/// Same from a string; relative profile paths against `base_dir`.
ContactCaseSpec ParseContactCase(const std::string& yaml_text, const std::string& virtual_path,
                                 const std::string& base_dir, const std::vector<schema::Override>& overrides,
                                 Diagnostics* diagnostics);

/// The resolved case, every key with its value (SI-suffixed as in the file), as YAML text.
std::string FormatResolvedContactCase(const ContactCaseSpec& spec);

/// The contact case file's schema (schema/schema.h); profile files resolve against `*base_dir`.
void DeclareContactCase(schema::Archive* a, ContactCaseSpec* spec, const std::string* base_dir);

}  // namespace ferro::io
