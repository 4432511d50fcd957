/// @file Bad input across the model-file kinds (track model, multibody model, run file, contact
/// case, irregularity records, --set values), run through the `ferro` program as a user would. Each row edits one shipped example (or gives a --set value) and expects exit code 2 with
/// a message that names the file and line of the edited text and the key path, and says what was
/// expected. Guards against crashes, hangs, silent defaults and internal check messages
/// ("condition … failed at src/…") reaching the user. The rows come from a mutation fuzzer's
/// findings over the examples (docs/validation.md, "Robustness").
/// Needs the `ferro` target built (or $FERRO_UNDER_TEST, tests/common/run_ferro.h).

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <unistd.h>

#include <gtest/gtest.h>

#include "../common/run_ferro.h"

namespace {

namespace fs = std::filesystem;

/* Removes the copy when the test program ends. */
struct RemoveAtExit {
  fs::path dir;
  ~RemoveAtExit() {
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
};

/* A copy of examples/ and data/ (the examples name files in both by relative paths), one per
   test process: ctest -j runs the rows as separate processes at the same time. */
const fs::path& Tree() {
  static const fs::path root = [] {
    const fs::path r = fs::temp_directory_path() / ("ferro_bad_input_cli_test_" + std::to_string(getpid()));
    fs::remove_all(r);
    fs::create_directories(r);
    fs::copy(FERRO_EXAMPLES_DIR, r / "examples", fs::copy_options::recursive);
    fs::copy(fs::path(FERRO_EXAMPLES_DIR).parent_path() / "data", r / "data", fs::copy_options::recursive);
    fs::create_directories(r / "examples" / "mbs-bogie" / "folder.yaml");  // a subsystem "file" that is a folder
    return r;
  }();
  static const RemoveAtExit cleanup{root};
  return root;
}

std::string ReadFile(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

struct Row {
  const char* name;
  const char* file;  ///< under the copied tree, e.g. "examples/mbs-pendulum/pendulum.yaml"
  std::vector<std::pair<std::string, std::string>> edits;  ///< text → replacement (every occurrence)
  const char* key;                                         ///< the key path the message must name
  const char* fragment;                                    ///< what it must say (expected …)
  const char* command{"check"};
  const char* args{""};  ///< more arguments (--set …); "<--set>" rows have no edits
  /// The text on the line the message must cite, when it is not the first edit's (a problem of
  /// several keys is reported at the map that joins them).
  const char* at{nullptr};
};

std::ostream& operator<<(std::ostream& os, const Row& r) { return os << r.name; }

/* The edited copy, written beside the example (so that its relative paths hold); returns its
   path and the 1-based line of the first replacement (0 if none). */
std::pair<fs::path, int> WriteEdited(const Row& row) {
  const fs::path original = Tree() / row.file;
  std::string text = ReadFile(original);
  std::size_t first = std::string::npos;
  for (const auto& [from, to] : row.edits) {
    std::size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << row.name << ": '" << from << "' is not in " << row.file;
    if (at == std::string::npos) continue;
    first = std::min(first, at);
    for (; at != std::string::npos; at = text.find(from, at + to.size())) text.replace(at, from.size(), to);
  }
  const fs::path edited = original.parent_path() / (std::string("bad_") + row.name + original.extension().string());
  std::ofstream(edited, std::ios::binary) << text;
  if (row.at != nullptr) {
    first = text.find(row.at);
    EXPECT_NE(first, std::string::npos) << row.name << ": '" << row.at << "' is not in the edited file";
  }
  const int line =
      first == std::string::npos ? 0 : 1 + static_cast<int>(std::count(text.begin(), text.begin() + first, '\n'));
  return {edited, line};
}

/* `ferro ARGS`, stopped after 60 s and at 4 GB: a hang or a runaway allocation is a failure,
   not a stuck test. */
ferro::test::RunResult RunWithLimits(const std::string& args) {
  return ferro::test::RunShell("ulimit -v 4000000; timeout 60 " + ferro::test::Ferro() + " " + args);
}

constexpr const char* kTrack = "examples/track-dynamics/track-literature-damping.yaml";
constexpr const char* kShortTrack = "examples/track-dynamics/receptance-literature-damping.yaml";
constexpr const char* kIrregular = "examples/track-irregularities/track.yaml";
constexpr const char* kPendulum = "examples/mbs-pendulum/pendulum.yaml";
constexpr const char* kVehicle = "examples/mbs-bogie/vehicle.yaml";
constexpr const char* kRun = "examples/manchester-vehicle1/run.yaml";
constexpr const char* kRecord = "data/irregularities/example_vertical_profile.csv";
constexpr const char* kCase = "examples/contact-manchester-a22/case.yaml";

using E = std::vector<std::pair<std::string, std::string>>;

class BadInput : public ::testing::TestWithParam<Row> {};

/* Legal but unusual values (schema::NumberField::usual): read with a warning at the file, line
   and key that names the usual range, exit 0. */
class SuspiciousInput : public ::testing::TestWithParam<Row> {};

TEST_P(SuspiciousInput, WarnsWithFileLineKeyAndTheUsualRange) {
  const Row& row = GetParam();
  const auto [path, line] = WriteEdited(row);
  const ferro::test::RunResult r = RunWithLimits(std::string("check '") + path.string() + "'");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  const std::string where = path.string() + ":" + std::to_string(line) + ":";
  EXPECT_NE(r.output.find(where), std::string::npos) << "expected '" << where << "' in:\n" << r.output;
  EXPECT_NE(r.output.find(std::string("warning: ") + row.key), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(row.fragment), std::string::npos) << "expected '" << row.fragment << "' in:\n" << r.output;
  const std::string warning = r.output.substr(r.output.find(where));
  EXPECT_EQ(r.output.find(warning.substr(0, warning.find('\n')), r.output.find(where) + 1), std::string::npos)
      << "the warning is printed twice:\n"
      << r.output;
  // The unedited example gives no such warning.
  const ferro::test::RunResult clean = RunWithLimits(std::string("check '") + (Tree() / row.file).string() + "'");
  EXPECT_EQ(clean.output.find(std::string("warning: ") + row.key), std::string::npos) << clean.output;
}

INSTANTIATE_TEST_SUITE_P(
    Rows, SuspiciousInput,
    ::testing::Values(Row{"speed_450", kRun, E{{"speed_kmh: 90", "speed_kmh: 450"}}, "run.speed_kmh",
                          "450 km/h is accepted but unusual: expected within (0, 400] km/h usually"},
                      Row{"exchange_step_1ms", kRun, E{{"time_step: 1.0e-4", "time_step: 1.0e-3"}}, "run.time_step",
                          "expected within [1e-06, 0.0002] s usually"},
                      Row{"sleeper_spacing_0_95", kTrack, E{{"spacing: 0.6  ", "spacing: 0.95  "}},
                          "sleeper_types.Sleeper1.spacing", "expected within [0.45, 0.85] m usually"},
                      Row{"friction_0_9", kCase, E{{"friction: 0.3", "friction: 0.9"}}, "contact.friction",
                          "expected within [0.05, 0.6] usually (wheel–rail adhesion"},
                      Row{"wheel_E_of_aluminium", kCase,
                          E{{"wheel_material: {E: 2.0992e11", "wheel_material: {E: 7e10"}}, "contact.wheel_material.E",
                          "expected within [190000000000, 220000000000] Pa usually"},
                      Row{"wheel_diameter_as_radius", kCase, E{{"nominal_radius_mm: 460}", "nominal_radius_mm: 920}"}},
                          "wheelset.wheels.left.nominal_radius_mm", "a diameter given as the radius?"},
                      Row{"carbody_mass_in_grams", kVehicle, E{{"mass: 32000,", "mass: 32000000,"}}, "bodies[0].mass",
                          "a mass in g?"}),
    [](const ::testing::TestParamInfo<Row>& row_info) { return std::string(row_info.param.name); });

TEST_P(BadInput, ExitTwoWithFileLineAndKey) {
  const Row& row = GetParam();
  const auto [path, line] = WriteEdited(row);
  const fs::path out_dir = Tree() / "out" / row.name;
  const bool writes = std::string(row.command) != "check";
  // An irregularity record is checked through the track that names it.
  const bool record = path.extension() == ".csv";
  std::string cmd = std::string(row.command) + " '" + (record ? (Tree() / kIrregular).string() : path.string()) + "' ";
  if (record) cmd += "--set 'irregularities.measured[0].file=" + path.string() + "' ";
  if (writes) cmd += "--out '" + out_dir.string() + "' --no-plots ";
  cmd += row.args;
  const ferro::test::RunResult r = RunWithLimits(cmd);
  EXPECT_EQ(r.exit_code, 2) << cmd << "\n" << r.output;
  // Where: the edited file at the edited line, or <--set> for a command-line value.
  const std::string where =
      row.edits.empty() ? std::string("<--set>: error: ") : path.string() + ":" + std::to_string(line) + ":";
  EXPECT_NE(r.output.find(where), std::string::npos) << "expected '" << where << "' in:\n" << r.output;
  EXPECT_NE(r.output.find(std::string("error: ") + row.key), std::string::npos)
      << "expected the key '" << row.key << "' in:\n"
      << r.output;
  EXPECT_NE(r.output.find(row.fragment), std::string::npos) << "expected '" << row.fragment << "' in:\n" << r.output;
  EXPECT_EQ(r.output.find("failed at src/"), std::string::npos) << r.output;  // no internal check text
}

/* An alias bomb: nine levels of ten aliases each expand to 10⁹ values from a dozen lines. */
const std::string kAliasBomb =
    "name: track-validation\n"
    "bomb0: &a0 [x, x, x, x, x, x, x, x, x, x]\n"
    "bomb1: &a1 [*a0, *a0, *a0, *a0, *a0, *a0, *a0, *a0, *a0, *a0]\n"
    "bomb2: &a2 [*a1, *a1, *a1, *a1, *a1, *a1, *a1, *a1, *a1, *a1]\n"
    "bomb3: &a3 [*a2, *a2, *a2, *a2, *a2, *a2, *a2, *a2, *a2, *a2]\n"
    "bomb4: &a4 [*a3, *a3, *a3, *a3, *a3, *a3, *a3, *a3, *a3, *a3]\n"
    "bomb5: &a5 [*a4, *a4, *a4, *a4, *a4, *a4, *a4, *a4, *a4, *a4]\n"
    "bomb6: &a6 [*a5, *a5, *a5, *a5, *a5, *a5, *a5, *a5, *a5, *a5]\n"
    "bomb7: &a7 [*a6, *a6, *a6, *a6, *a6, *a6, *a6, *a6, *a6, *a6]\n"
    "bomb8: [*a7, *a7, *a7, *a7, *a7, *a7, *a7, *a7, *a7, *a7]\n";

INSTANTIATE_TEST_SUITE_P(
    Rows, BadInput,
    ::testing::Values(
        /* Track model: sizes a file can ask for (hangs or unbounded memory before). */
        Row{"sleeper_spacing_1e-7", kTrack, E{{"spacing: 0.6  ", "spacing: 1e-7  "}}, "track_types[0]",
            "expected at most 2e+06 nodes in the whole track", "check", "", "- {name: Track1"},
        Row{"rail_nodes_1e8", kTrack, E{{"rail_nodes_between_sleepers: 5", "rail_nodes_between_sleepers: 100000000"}},
            "sleeper_types.Sleeper1.rail_nodes_between_sleepers", "expected an integer within [0, 1000]"},
        Row{"refinement_1e8", kTrack, E{{"refinement_level: 1,", "refinement_level: 100000000,"}},
            "track_types[0].refinement_level", "expected an integer within [1, 1000]"},
        Row{"refinement_1000_spacing", kTrack,
            E{{"refinement_level: 1,", "refinement_level: 1000,"},
              {"rail_nodes_between_sleepers: 5", "rail_nodes_between_sleepers: 1000"}},
            "track_types[0]", "the mesh is too large"},
        Row{"track_length_1e308", kTrack, E{{"length: 500.0", "length: 1e308"}}, "track_types[0]",
            "the mesh is too large"},
        Row{"sleeper_mesh_1e9", kTrack, E{{"middle_intermediate_nodes: 0", "middle_intermediate_nodes: 1000000000"}},
            "sleeper_geometries.A.mesh.middle_intermediate_nodes", "expected an integer within [0, 1000]"},
        Row{"receptance_frequencies_1e9", kTrack, E{{"num_frequencies: 300", "num_frequencies: 1000000000"}},
            "receptance.num_frequencies", "expected an integer within [2, 100000]"},
        Row{"num_modes_1e9", kTrack, E{{"num_modes: 20", "num_modes: 1000000000"}}, "modes.num_modes",
            "expected an integer within [1, 1000]"},
        Row{"vtk_modes_1e6", kTrack, E{{"vtk_modes: 6", "vtk_modes: 1000000"}}, "modes.vtk_modes",
            "expected an integer within [0, 1000]"},
        Row{"max_iterations_1e9", kTrack, E{{"max_iterations: 20", "max_iterations: 1000000000"}},
            "dynamic_analysis.integrator.max_iterations", "expected an integer within [1, 1000]"},
        Row{"duration_1e308", kTrack, E{{"duration: 0.4 ", "duration: 1e308 "}}, "dynamic_analysis.duration",
            "too many time steps"},
        Row{"time_step_1e-15", kTrack,
            E{{"duration: 0.4 ", "duration: 0.01 "}, {"time_step: 1.0e-4", "time_step: 1.0e-15"}},
            "dynamic_analysis.duration", "too many time steps"},
        /* Track model: silent nonsense before (NaN columns, a 20 km deflection). */
        Row{"time_step_1000s", kTrack, E{{"time_step: 1.0e-4", "time_step: 1000"}},
            "dynamic_analysis.integrator.time_step", "expected a time step in s within (0, 0.01]"},
        Row{"speed_1e12_kmh", kTrack, E{{"speed_kmh: 90.0", "speed_kmh: 1e12"}}, "dynamic_analysis.speed_kmh",
            "expected a speed in km/h within [-600, 600]"},
        Row{"load_leaves_track", kTrack, E{{"duration: 0.4 ", "duration: 20.0 "}}, "dynamic_analysis.duration",
            "moving load 'wheel_left' leaves the track at t = 10.2 s"},
        Row{"load_leaves_backwards", kTrack,
            E{{"speed_kmh: 90.0", "speed_kmh: -600"}, {"duration: 0.4 ", "duration: 2 "}}, "dynamic_analysis.duration",
            "leaves the track at t = 1.47 s"},
        Row{"rail_E_200_Pa", kTrack, E{{"E: 200.0e9", "E: 200"}}, "rail_types.UIC60.E",
            "expected a Young's modulus in Pa within [100000000, 10000000000000], got '200'; hint: moduli are in Pa"},
        Row{"rail_E_in_GPa", kTrack, E{{"E: 200.0e9", "E: 200e3"}}, "rail_types.UIC60.E", "got '200e3'"},
        Row{"rail_G_in_GPa", kTrack, E{{"G: 79.3e9", "G: 79.3"}}, "rail_types.UIC60.G",
            "expected a shear modulus in Pa within"},
        Row{"sleeper_E_in_MPa", kTrack, E{{"middle: {E: 65.0e9", "middle: {E: 65000"}}, "sleeper_geometries.A.middle.E",
            "expected a Young's modulus in Pa within"},
        Row{"rail_density_in_g_per_m3", kTrack, E{{"density: 7806.0", "density: 7.806e6"}}, "rail_types.UIC60.density",
            "expected a density in kg/m³ within [0, 25000]"},
        Row{"poisson_0_7", kTrack, E{{"nu: 0.29", "nu: 0.7"}}, "rail_types.UIC60.nu",
            "expected a Poisson's ratio within [0, 0.5)"},
        Row{"rail_area_negative", kTrack, E{{"A: 7.686e-3", "A: -7.686e-3"}}, "rail_types.UIC60.A",
            "expected an area in m² > 0"},
        Row{"quoted_modulus", kTrack, E{{"E: 200.0e9", "E: \"200.0e9\""}}, "rail_types.UIC60.E",
            "hint: remove the quotes"},
        Row{"gravity_1e300", kTrack, E{{"gravity: 9.81", "gravity: 1e300"}}, "constants.gravity",
            "expected an acceleration in m/s² within [0, 100]"},
        Row{"receptance_f_max_1e300", kTrack, E{{"f_max_hz: 3000.0", "f_max_hz: 1e300"}}, "receptance.f_max_hz",
            "expected a frequency in Hz within (0, 100000]"},
        Row{"modes_shift_1e300", kTrack, E{{"shift_hz: 0.0", "shift_hz: 1e300"}}, "modes.shift_hz",
            "expected a frequency in Hz within [0, 100000]"},
        Row{"deformation_scale_1e308", kTrack, E{{"deformation_scale_factor: 100", "deformation_scale_factor: 1e308"}},
            "output.deformation_scale_factor", "expected a scale factor within (0, 1000000]"},
        Row{"load_off_track", kTrack, E{{"s0: 245.0", "s0: 1e9"}}, "dynamic_analysis.moving_loads[0].s0",
            "off the track"},
        Row{"output_every_0", kTrack, E{{"every: 1  ", "every: 0  "}}, "dynamic_analysis.outputs.every",
            "expected an integer"},
        Row{"rail_distance_0", kTrack, E{{"rail_distance: 1.5", "rail_distance: 0"}}, "geometry.straight.rail_distance",
            "expected a distance in m > 0"},
        Row{"unknown_key", kTrack, E{{"    nu: 0.29", "    nuu: 0.29"}}, "rail_types.UIC60", "did you mean 'nu'"},
        Row{"yaml_alias_bomb", kTrack, E{{"name: track-validation\n", kAliasBomb}}, "bomb6",
            "the document is too large; expected at most 2000000 values", "check", "", "bomb6:"},
        /* Track model: an internal check that users could reach (num_modes ≥ the DOFs of a 1.2 m track). */
        Row{"num_modes_above_dofs", kShortTrack,
            E{{"length: 36.0", "length: 1.2"}, {"s: 18.0}", "s: 0.6}"}, {"num_modes: 30", "num_modes: 1000"}},
            "modes.num_modes", "more modes than the track has", "track-modes", "", "modes:"},
        /* Irregularities. */
        Row{"synthetic_spacing_1e-9", kIrregular, E{{"sample_spacing: 0.25", "sample_spacing: 1e-9"}}, "irregularities",
            "too many samples", "check", "", "irregularities:\n"},
        Row{"synthetic_spectrum_typo", kIrregular, E{{"spectrum: db_low", "spectrum: db_lo"}},
            "irregularities.synthetic[0].spectrum", "expected one of"},
        Row{"synthetic_wavelength_negative", kIrregular, E{{"wavelength_min: 1.0", "wavelength_min: -1.0"}},
            "irregularities.synthetic[0].wavelength_min", "expected a wavelength in m > 0"},
        Row{"record_unit_unknown", kRecord, E{{"distance_m,value_mm", "distance_m,value_furlong"}},
            "irregularities.measured.file", "unknown value unit 'furlong'"},
        Row{"record_value_1e6_mm", kRecord, E{{"0.25,0.0045", "0.25,1e6"}}, "irregularities.measured.file",
            "not a track irregularity; expected |value| <= 100 mm, got 1000000 mm"},
        Row{"record_value_in_um_as_mm", kRecord, E{{"0.25,0.0045", "0.25,450"}}, "irregularities.measured.file",
            "expected |value| <= 100 mm"},
        Row{"record_distance_decreasing", kRecord, E{{"0.25,0.0045", "-0.25,0.0045"}}, "irregularities.measured.file",
            "the distance must increase strictly"},
        Row{"record_value_text", kRecord, E{{"0.25,0.0045", "0.25,abc"}}, "irregularities.measured.file", "expected"},
        /* Multibody model. */
        Row{"mbs_output_step_1e-15", kPendulum, E{{"output_step: 0.01", "output_step: 1e-15"}},
            "simulation.output_step", "too many output samples; expected t_end / output_step <= 1e+07", "mbs"},
        Row{"mbs_t_end_2_pow_31", kPendulum, E{{"t_end: 10.0", "t_end: 2147483648"}}, "simulation.t_end",
            "expected an end time in s within (0, 1000000]", "mbs"},
        Row{"mbs_t_end_1e308", kPendulum, E{{"t_end: 10.0", "t_end: 1e308"}}, "simulation.t_end",
            "expected an end time in s within (0, 1000000]", "mbs"},
        Row{"mbs_output_step_huge", kPendulum, E{{"output_step: 0.01", "output_step: 1e300"}}, "simulation.output_step",
            "expected an output step in s within (0, 1000000]"},
        Row{"mbs_mass_negative", kPendulum, E{{"mass: 2.0 ", "mass: -2.0 "}}, "bodies[0].mass", "expected"},
        Row{"mbs_rtol_zero", kPendulum, E{{"relative_tolerance: 1.0e-8", "relative_tolerance: 0"}},
            "simulation.relative_tolerance", "expected a number > 0"},
        Row{"mbs_vtk_every_negative", kPendulum, E{{"vtk_every: 5", "vtk_every: -5"}}, "simulation.vtk_every",
            "expected an integer"},
        Row{"mbs_body_undefined", kPendulum, E{{"body_j: bob", "body_j: bobb"}}, "joints[0].body_j", "bobb"},
        Row{"mbs_joint_type_typo", kPendulum, E{{"type: revolute", "type: revolut"}}, "joints[0].type",
            "did you mean 'revolute'"},
        Row{"mbs_inertia_two_values", kPendulum, E{{"inertia: [0.05, 0.05, 0.05]", "inertia: [0.05, 0.05]"}},
            "bodies[0].inertia", "expected"},
        Row{"mbs_subsystem_is_a_folder", kVehicle, E{{"file: bogie.yaml", "file: folder.yaml"}},
            "subsystems.bogie.file", "cannot read the subsystem file; expected a readable file"},
        Row{"mbs_subsystem_missing", kVehicle, E{{"file: bogie.yaml", "file: no_such_bogie.yaml"}},
            "subsystems.bogie.file", "cannot read the subsystem file"},
        /* Run file. */
        Row{"run_speed_1e12", kRun, E{{"speed_kmh: 90", "speed_kmh: 1e12"}}, "run.speed_kmh", "within (0, 600]"},
        Row{"run_duration_1e308", kRun, E{{"duration: 18", "duration: 1e308"}}, "run.duration", "within (0, 3600]"},
        Row{"run_time_step_1e-15", kRun, E{{"time_step: 1.0e-4", "time_step: 1.0e-15"}}, "run.time_step",
            "within [1e-06, 0.01]"},
        Row{"run_output_every_0", kRun, E{{"output_every: 10", "output_every: 0"}}, "run.output_every",
            "expected an integer"},
        Row{"run_window_1e9", kRun, E{{"window_length: 60", "window_length: 1e9"}}, "track.window_length",
            "within [10, 10000]"},
        Row{"run_offset_200_mm", kRun, E{{"initial_lateral_offset_mm: 2", "initial_lateral_offset_mm: 200"}},
            "run.initial_lateral_offset_mm", "within [-20, 20]"},
        Row{"run_skip_after_end", kRun, E{{"skip_time: 1 ", "skip_time: 100 "}}, "run.skip_time",
            "expected a skip time below the duration"},
        Row{"run_rail_depth_negative", kRun, E{{"rail_axis_depth_mm: 91.05", "rail_axis_depth_mm: -1"}},
            "track.rail_axis_depth_mm", "within [0, 300]"},
        Row{"run_on_typo", kRun, E{{"run_on: [flexible, rigid]", "run_on: [flexible, rigd]"}}, "track.run_on[1]",
            "expected one of"},
        Row{"run_rtol_1", kRun, E{{"rtol: 1.0e-5", "rtol: 1"}}, "vehicle_integrator.rtol", "within (0, 0.01]"},
        Row{"run_critical_resolution_0", kRun, E{{"resolution_kmh: 10", "resolution_kmh: 0"}},
            "critical_speed.resolution_kmh", "within (0, 100]"},
        Row{"run_vehicle_missing", kRun, E{{"model: vehicle.yaml", "model: no_such_vehicle.yaml"}}, "vehicle.model",
            "no_such_vehicle.yaml"},
        Row{"run_extent_typo", kRun, E{{"extent: window", "extent: windw"}}, "track.extent", "did you mean 'window'"},
        /* A file name longer than the file system takes: std::filesystem threw (found by the fuzzer). */
        Row{"run_track_file_name_too_long", kRun,
            E{{"model: ../track-dynamics/track-literature-damping.yaml",
               "model: ../track-dynamics/" + std::string(300, 'g') + ".yaml"}},
            "track.model", "expected an existing file"},
        /* Contact case (`ferro contact`, `ferro conicity`): ranges, counts, enums, plausibility. */
        Row{"case_back_to_back_negative", kCase, E{{"back_to_back_mm: 1360", "back_to_back_mm: -1360"}},
            "wheelset.back_to_back_mm", "expected a distance in mm > 0", "contact"},
        Row{"case_gauge_zero", kCase, E{{"gauge_mm: 1435", "gauge_mm: 0"}}, "track.gauge_mm",
            "expected a gauge in mm > 0", "contact"},
        Row{"case_gauge_depth_80", kCase, E{{"gauge_depth_mm: 14", "gauge_depth_mm: 80"}}, "track.gauge_depth_mm",
            "within (0, 50]", "contact"},
        Row{"case_inclination_1_0", kCase, E{{"inclination: \"1:40\"}\n    right", "inclination: \"1:0\"}\n    right"}},
            "track.rails.left.inclination", "a ratio such as \"1:40\"", "contact"},
        Row{"case_radius_negative", kCase,
            E{{"nominal_radius_mm: 460}\n    right", "nominal_radius_mm: -460}\n    right"}},
            "wheelset.wheels.left.nominal_radius_mm", "expected a radius in mm > 0", "contact"},
        Row{"case_profile_missing", kCase,
            E{{"left: {profile: ../../data/profiles/S1002.csv", "left: {profile: ../../data/profiles/missing.csv"}},
            "wheelset.wheels.left.profile", "expected an existing file", "contact"},
        Row{"case_E_200_Pa", kCase, E{{"wheel_material: {E: 2.0992e11", "wheel_material: {E: 200"}},
            "contact.wheel_material.E", "moduli are in Pa", "contact"},
        Row{"case_E_nan", kCase, E{{"wheel_material: {E: 2.0992e11", "wheel_material: {E: .nan"}},
            "contact.wheel_material.E", "got '.nan'", "contact"},
        Row{"case_nu_0_7", kCase, E{{"nu: 0.28}\n  rail", "nu: 0.7}\n  rail"}}, "contact.wheel_material.nu",
            "within [0, 0.4999]", "contact"},
        Row{"case_damping_law_typo", kCase, E{{"normal_damping: lankarani_nikravesh", "normal_damping: lankarani"}},
            "contact.normal_damping", "expected one of {none, lankarani_nikravesh", "contact"},
        Row{"case_restitution_1_5", kCase, E{{"restitution: 0.9", "restitution: 1.5"}}, "contact.restitution",
            "within (0, 1]", "contact"},
        Row{"case_creep_model_typo", kCase, E{{"creep_model: fastsim", "creep_model: fastsimm"}}, "contact.creep_model",
            "did you mean 'fastsim'", "contact"},
        Row{"case_friction_20", kCase, E{{"friction: 0.3", "friction: 20"}}, "contact.friction", "within [0, 10]",
            "contact"},
        Row{"case_unknown_key", kCase, E{{"friction: 0.3", "frictoin: 0.3"}}, "contact",
            "unknown key 'frictoin' (did you mean 'friction'?)", "contact"},
        Row{"case_duplicate_key", kCase, E{{"friction: 0.3", "friction: 0.3\n  friction: 0.4"}}, "contact.friction",
            "duplicate key 'friction'", "contact", "", "friction: 0.4"},
        Row{"case_fastsim_grid_1e5", kCase, E{{"friction: 0.3", "friction: 0.3\n  fastsim: {nx: 100000, ny: 20}"}},
            "contact.fastsim.nx", "within [2, 1000]", "contact", "", "fastsim: {nx"},
        Row{"case_normal_model_typo", kCase, E{{"friction: 0.3", "friction: 0.3\n  normal_model: herz"}},
            "contact.normal_model", "did you mean 'hertz'", "contact", "", "normal_model: herz"},
        Row{"case_kp_epsilon_5", kCase,
            E{{"friction: 0.3", "friction: 0.3\n  normal_model: kik_piotrowski\n  kik_piotrowski: {epsilon: 5}"}},
            "contact.kik_piotrowski.epsilon", "within (0, 1]", "contact", "", "kik_piotrowski: {epsilon"},
        Row{"case_profile_format_typo", kCase,
            E{{"left: {profile: ../../data/profiles/60E1.csv,",
               "left: {profile: ../../data/profiles/60E1.csv, format: xyz,"}},
            "track.rails.left.format", "expected one of {auto, csv, en15302, simpack}", "contact"},
        Row{"case_wheel_load_negative", kCase, E{{"wheel_load: 10000", "wheel_load: -1"}}, "sweep.wheel_load",
            "expected a load in N > 0", "contact"},
        Row{"case_wheel_load_inf", kCase, E{{"wheel_load: 10000", "wheel_load: .inf"}}, "sweep.wheel_load",
            "got '.inf'", "contact"},
        Row{"case_speed_zero", kCase, E{{"speed: 2\n", "speed: 0\n"}}, "sweep.speed", "expected a speed in m/s > 0",
            "contact"},
        Row{"case_sweep_step_1e_9", kCase, E{{"step: 0.5}\n  yaw", "step: 1e-9}\n  yaw"}}, "sweep.lateral_mm.step",
            "expected at most 100000 sweep steps", "contact"},
        Row{"case_sweep_to_below_from", kCase, E{{"{from: 0, to: 10, step: 0.5}", "{from: 0, to: -5, step: 0.5}"}},
            "sweep.lateral_mm.to", "expected to >= from", "contact"},
        Row{"case_yaw_500", kCase, E{{"yaw_mrad: {from: 0, to: 24}", "yaw_mrad: {from: 0, to: 500}"}},
            "sweep.yaw_mrad.to", "within [-200, 200]", "contact"},
        Row{"case_conicity_range_100", kCase, E{{"lateral_range_mm: 10", "lateral_range_mm: 100"}},
            "conicity.lateral_range_mm", "within (0, 30]", "conicity"},
        Row{"case_conicity_step_1e_12", kCase, E{{"lateral_step_mm: 0.1", "lateral_step_mm: 1e-12"}},
            "conicity.lateral_step_mm", "expected at most 100000 Δr(y) points on each side", "conicity"},
        Row{"case_amplitude_step_1e_9", kCase, E{{"to: 8, step: 0.5}", "to: 8, step: 1e-9}"}},
            "conicity.amplitudes_mm.step", "expected at most 10000 amplitudes", "conicity"},
        Row{"case_amplitude_from_above_to", kCase, E{{"{from: 0.5, to: 8", "{from: 9, to: 8"}},
            "conicity.amplitudes_mm.from", "expected from <= to (8 mm), got 9 mm", "conicity"},
        Row{"case_amplitude_beyond_range", kCase, E{{"to: 8, step: 0.5}", "to: 20, step: 0.5}"}},
            "conicity.amplitudes_mm.to", "expected an amplitude <= lateral_range_mm (10 mm), got 20 mm", "conicity"},
        /* --set values (located at <--set>). */
        Row{"set_rail_E_200", kTrack, E{}, "rail_types.UIC60.E", "got '200'", "check", "--set rail_types.UIC60.E=200"},
        Row{"set_nodes_1e8", kTrack, E{}, "sleeper_types.Sleeper1.rail_nodes_between_sleepers", "within [0, 1000]",
            "check", "--set sleeper_types.Sleeper1.rail_nodes_between_sleepers=100000000"},
        Row{"set_frequencies_not_integer", kTrack, E{}, "receptance.num_frequencies", "expected an integer", "check",
            "--set receptance.num_frequencies=1e9"},
        Row{"set_mbs_output_step", kPendulum, E{}, "simulation.output_step", "too many output samples", "mbs",
            "--set simulation.output_step=1e-15"},
        Row{"set_run_speed", kRun, E{}, "run.speed_kmh", "within (0, 600]", "check", "--set run.speed_kmh=1e12"},
        Row{"set_run_checkpoint_negative", kRun, E{}, "run.checkpoint_every", "within [0, 3600]", "check",
            "--set run.checkpoint_every=-1"},
        Row{"set_run_checkpoint_every_frame", kRun, E{}, "run.checkpoint_every", "at least 0.01 s", "check",
            "--set run.checkpoint_every=1e-6"},
        Row{"set_run_track_E", kRun, E{}, "rail_types.UIC60.E", "within [100000000", "check",
            "--set track.model.rail_types.UIC60.E=200"},
        Row{"set_dynamic_speed", kTrack, E{}, "dynamic_analysis.speed_kmh", "within [-600, 600]", "track-dynamic",
            "--no-progress --set dynamic_analysis.speed_kmh=1e12"}),
    [](const ::testing::TestParamInfo<Row>& row_info) {
      std::string name = row_info.param.name;
      std::replace(name.begin(), name.end(), '-', '_');  // gtest names: letters, digits, _
      return name;
    });

}  // namespace
