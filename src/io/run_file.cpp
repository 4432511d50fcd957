#include "io/run_file.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "io/contact_case_file.h"
#include "io/mbs_model_file.h"
#include "schema/schema.h"
#include "multibody/state_layout.h"
#include "schema/yaml_util.h"

namespace ferro::io {

namespace {

using schema::Archive;
using schema::IntegerField;
using schema::ListField;
using schema::MapField;
using schema::NumberField;
using schema::TextField;

// clang-format off
// The schema declaration below is a table, one key per call with its fields on a line or two;
// clang-format (14 to 19) would put every designated field on a line of its own.
void DeclareRailBody(Archive* a, cosim::RailBodySpec* b) {
  a->Number({.key = "mass", .value = &b->mass, .noun = "a mass", .unit = schema::SiUnit("kg"),
             .range = schema::AboveUpTo(0.0, 1e4), .doc = "per wheel (Jenkins et al. 1974)"});
  a->Number({.key = "vertical_stiffness", .value = &b->vertical_stiffness, .noun = "a stiffness",
             .unit = schema::SiUnit("N/m"), .range = schema::AboveUpTo(0.0, 1e11), .doc = "vertical track stiffness under one wheel"});
  a->Number({.key = "vertical_damping", .value = &b->vertical_damping, .noun = "a damping",
             .unit = schema::SiUnit("N s/m"), .range = schema::Within(0.0, 1e9), .doc = "vertical track damping under one wheel"});
  a->Number({.key = "lateral_stiffness", .value = &b->lateral_stiffness, .noun = "a stiffness",
             .unit = schema::SiUnit("N/m"), .range = schema::AboveUpTo(0.0, 1e11), .doc = "lateral track stiffness at the rail head"});
  a->Number({.key = "lateral_damping", .value = &b->lateral_damping, .noun = "a damping",
             .unit = schema::SiUnit("N s/m"), .range = schema::Within(0.0, 1e9), .doc = "lateral track damping at the rail head"});
}

void DeclareVehicle(Archive* a, RunFileSpec* spec, const std::string* base_dir) {
  cosim::VehicleRunSpec& v = spec->run.vehicle;
  a->Text({.key = "model", .value = &v.model_file, .required = true, .doc = "a multibody model file (section \"Multibody model files\"): wheelsets free, cm at the axle centre at z = r0, body y along the axle; z = 0 is the top of rail, the carbody centre at x = 0",
           .file_base_dir = base_dir, .subsystem_overrides = &spec->vehicle_overrides});
  ListField wheelsets = schema::ListOf("wheelsets", &v.wheelsets, [](Archive* item, std::string* name) {
    item->Text({.key = "", .value = name, .required = true});
  }, "1 to 8 body names, front to back");
  wheelsets.min_items = 1;
  wheelsets.max_items = cosim::kMaxWheelsets;
  wheelsets.item_noun = "wheelset body name";
  wheelsets.required = true;
  a->List(wheelsets);
  a->Text({.key = "carbody", .value = &v.carbody, .doc = "body name for the carbody accelerations",
           .echo_when_empty = false});
  ListField bogies = schema::ListOf("bogie_frames", &v.bogie_frames, [](Archive* item, std::string* name) {
    item->Text({.key = "", .value = name, .required = true});
  }, "body names of the bogie frames, front to back: their accelerations (EN 14363 ÿ+, z̈+) are assessed");
  bogies.max_items = cosim::kMaxWheelsets;
  bogies.item_noun = "bogie frame body name";
  a->List(bogies);
  a->Number({.key = "floor_height", .value = &v.floor_height, .noun = "a height", .unit = schema::SiUnit("m"),
             .range = schema::Within(0.0, 10.0),
             .doc = "car-body floor above the top of rail at assembly: the EN 12299 measuring points (over the bogie centres, at the car centre) and ÿ*, z̈* are on the floor there"});
}

void DeclareTrack(Archive* a, RunFileSpec* spec, const std::string* base_dir) {
  cosim::RunSpec& run = spec->run;
  a->Text({.key = "model", .value = &run.track_file, .required = true, .doc = "a track model file; its geometry, FE data and `dynamic_analysis.integrator` (scheme, β, γ) are used, its moving loads are not",
           .file_base_dir = base_dir, .subsystem_overrides = &spec->track_overrides});
  ListField run_on = schema::ListOf("run_on", &run.tracks, [](Archive* item, cosim::TrackFlexibility* t) {
    schema::Choice<cosim::TrackFlexibility>(item, "", t, {{"flexible", cosim::TrackFlexibility::kFlexible},
                                                          {"rigid", cosim::TrackFlexibility::kRigid}}, "", true);
  }, "`flexible`, `rigid` or both: one result folder each");
  run_on.min_items = 1;
  run_on.max_items = 2;
  run_on.item_noun = "track model";
  run_on.scalar_is_one_item = true;
  a->List(run_on);
  schema::Choice<cosim::FlexibleTrackExtent>(a, "extent", &run.extent, {{"window", cosim::FlexibleTrackExtent::kWindow},
                                                                         {"whole", cosim::FlexibleTrackExtent::kWholeTrack}},
                                             "`window`: a window of the track's structure travelling with the vehicle, on straight or curved, smooth or irregular track of one track type (docs/cosim.md §2a); `whole`: every element of the track model");
  a->Number({.key = "window_length", .value = &run.window_length, .noun = "a window length", .unit = schema::SiUnit("m"),
             .range = schema::Within(10.0, 1e4), .doc = "at least the wheelsets' span + 16 m"});
  a->Number({.key = "rail_axis_depth_mm", .value = &run.rail_axis_depth, .noun = "a depth", .unit = schema::kMillimetre,
             .range = schema::Within(0.0, 300.0), .doc = "top of rail to the rail's beam axis (60E1)"});
  a->Number({.key = "tol_displacement", .value = &run.track_tol_displacement, .noun = "a tolerance",
             .unit = schema::SiUnit("m"), .range = schema::AboveUpTo(0.0, 1e-3),
             .doc = "ε_d of the coupled iterations"});
  a->Number({.key = "tol_velocity", .value = &run.track_tol_velocity, .noun = "a tolerance", .unit = schema::SiUnit("m/s"),
             .range = schema::AboveUpTo(0.0, 1.0), .doc = "ε_v (default ε_d·γ/(βΔt))"});
  a->Integer({.key = "max_iterations", .value = &run.track_max_iterations, .min = 2,
              .doc = "predictor–corrector iterations per step before the run stops"});
  a->Map({.key = "rail_body", .declare = [&run](Archive* m) { DeclareRailBody(m, &run.rail_body); },
          .doc = "rigid track only: a rail mass on spring–dampers under each wheel (docs/cosim.md §1); `none`: immovable rails",
          .present = &run.rail_body.enabled, .absent_word = "none"});
}

void DeclareRun(Archive* a, cosim::RunSpec* run) {
  a->Number({.key = "speed_kmh", .value = &run->speed, .noun = "a speed", .unit = schema::kKmPerHour,
             .range = schema::AboveUpTo(0.0, 600.0), .required = true, .doc = "running speed",
             .usual = schema::AboveUpTo(0.0, 400.0),
             .usual_why = "faster than any service train; the critical-speed search sets its own speeds"});
  a->Number({.key = "duration", .value = &run->duration, .noun = "a duration", .unit = schema::SiUnit("s"),
             .range = schema::AboveUpTo(0.0, 3600.0), .required = true, .doc = "simulated time"});
  a->Number({.key = "start_s", .value = &run->start_s, .noun = "an arc length", .unit = schema::SiUnit("m"),
             .range = schema::Within(-1e7, 1e7), .required = true, .doc = "arc length of the carbody centre at t = 0; the wheelsets must stay 2 m inside the track for the whole run"});
  a->Number({.key = "initial_lateral_offset_mm", .value = &run->initial_lateral_offset, .noun = "an offset",
             .unit = schema::kMillimetre, .range = schema::Within(-20.0, 20.0),
             .doc = "the whole vehicle shifted to the left (+) at t = 0"});
  a->Number({.key = "initial_yaw_mrad", .value = &run->initial_yaw, .noun = "a yaw", .unit = schema::kMilliradian,
             .range = schema::Within(-50.0, 50.0), .doc = "yaw of the whole vehicle at t = 0"});
  a->Number({.key = "skip_time", .value = &run->skip_time, .noun = "a time", .unit = schema::SiUnit("s"),
             .range = schema::Within(0.0, 3600.0), .doc = "below the duration: omitted from the plots and the metrics"});
  a->Number({.key = "irregularity_run_in", .value = &run->irregularity_run_in, .noun = "a length",
             .unit = schema::SiUnit("m"), .range = schema::Within(0.0, 1e4),
             .doc = "the track's irregularities are 0 behind the front wheelset's start and fade in (raised cosine) over this length ahead of it (0: no fade; docs/cosim.md §4)"});
  a->Number({.key = "time_step", .value = &run->track_time_step, .noun = "a time step", .unit = schema::SiUnit("s"),
             .range = schema::Within(1e-6, 1e-2), .doc = "the track's step and the exchange interval",
             .usual = schema::Within(1e-6, 2e-4),
             .usual_why = "the coupled run's convergence in the exchange step is shown up to 2e-4 s, docs/cosim.md §2"});
  a->Integer({.key = "output_every", .value = &run->output_every, .min = 1, .doc = "exchange steps per CSV row (rigid track: the communication interval)"});
  a->Integer({.key = "vtk_every", .value = &run->vtk_every, .min = 0, .doc = "exchange steps per VTK frame (0: none)"});
  a->Number({.key = "checkpoint_every", .value = &run->checkpoint_every, .noun = "an interval",
             .unit = schema::SiUnit("s"), .range = schema::Within(0.0, 3600.0),
             .doc = "simulated time between the checkpoints `ferro run --resume` continues from (in_process runs; 0: none; docs/cosim.md §5)"});
  schema::Choice<cosim::Deployment>(a, "deployment", &run->deployment,
                                    {{"in_process", cosim::Deployment::kInProcess}, {"mapped", cosim::Deployment::kMapped}},
                                    "one program, or two exchanging through a memory-mapped file");
  a->Map({.key = "derailment", .declare = [run](Archive* m) {
            m->Number({.key = "lateral_mm", .value = &run->derailment.lateral, .noun = "a distance",
                       .unit = schema::kMillimetre, .range = schema::Within(1.0, 100.0),
                       .doc = "a wheelset this far off the track centre has derailed (the flange has climbed the rail)"});
            m->Number({.key = "lift_mm", .value = &run->derailment.lift, .noun = "a height", .unit = schema::kMillimetre,
                       .range = schema::Within(1.0, 100.0),
                       .doc = "a wheel this far above its rail, out of contact, has derailed"});
          },
          .doc = "limits that stop the run as a derailment, on accepted states (docs/cosim.md §5)"});
  a->Check("checkpoint_every", [run] {
    return run->checkpoint_every == 0.0 || run->checkpoint_every >= 0.01
               ? std::string()
               : fmt::format("expected 0 (no checkpoints) or at least 0.01 s (each checkpoint writes the whole "
                             "state of the run), got {} s",
                             run->checkpoint_every);
  });
  a->Check("skip_time", [run] {
    return run->skip_time < run->duration
               ? std::string()
               : fmt::format("expected a skip time below the duration {} s, got {} s", run->duration, run->skip_time);
  });
}

void DeclareIntegrator(Archive* a, cosim::RunSpec* run) {
  schema::Choice<bool>(a, "method", &run->vehicle_bdf, {{"adams", false}, {"bdf", true}},
                       "CVODE's Adams–Moulton (non-stiff) or BDF (stiff) method");
  a->Number({.key = "rtol", .value = &run->vehicle_rtol, .noun = "a relative tolerance", .range = schema::AboveUpTo(0.0, 1e-2),
             .doc = "relative tolerance"});
  a->Number({.key = "atol", .value = &run->vehicle_atol, .noun = "an absolute tolerance", .range = schema::AboveUpTo(0.0, 1e-2),
             .doc = "absolute tolerance (SI units of each state)"});
  a->Number({.key = "max_step", .value = &run->vehicle_max_step, .noun = "a step", .unit = schema::SiUnit("s"),
             .range = schema::Within(0.0, 1.0), .doc = "largest internal step (0: no limit)"});
}

void DeclareCriticalSpeed(Archive* a, CriticalSpeedSpec* c) {
  a->Number({.key = "from_kmh", .value = &c->from, .noun = "a speed", .unit = schema::kKmPerHour,
             .range = schema::AboveUpTo(0.0, 600.0), .doc = "lower end of the search"});
  a->Number({.key = "to_kmh", .value = &c->to, .noun = "a speed", .unit = schema::kKmPerHour,
             .range = schema::AboveUpTo(0.0, 600.0), .doc = "upper end of the search, above `from_kmh`"});
  a->Number({.key = "resolution_kmh", .value = &c->resolution, .noun = "a speed step", .unit = schema::kKmPerHour,
             .range = schema::AboveUpTo(0.0, 100.0), .doc = "the bisection stops when the bracket is this narrow"});
  a->Number({.key = "duration", .value = &c->duration, .noun = "a duration", .unit = schema::SiUnit("s"),
             .range = schema::AboveUpTo(0.0, 600.0), .doc = "simulated time of each run"});
  a->Number({.key = "lateral_offset_mm", .value = &c->lateral_offset, .noun = "an offset", .unit = schema::kMillimetre,
             .range = schema::AboveUpTo(0.0, 20.0), .doc = "the initial lateral offset that starts the hunting"});
  a->Check("", [c] {
    return c->to > c->from ? std::string()
                           : fmt::format("expected to_kmh above from_kmh ({} km/h), got {} km/h", 3.6 * c->from, 3.6 * c->to);
  });
}

void DeclareStabilityDiagram(Archive* a, cosim::StabilityDiagramSpec* d) {
  a->Number({.key = "from_kmh", .value = &d->from, .noun = "a speed", .unit = schema::kKmPerHour,
             .range = schema::AboveUpTo(0.0, 600.0), .doc = "the lowest speed of the diagram"});
  a->Number({.key = "to_kmh", .value = &d->to, .noun = "a speed", .unit = schema::kKmPerHour,
             .range = schema::AboveUpTo(0.0, 600.0), .doc = "the highest speed, above `from_kmh`"});
  a->Number({.key = "step_kmh", .value = &d->step, .noun = "a speed step", .unit = schema::kKmPerHour,
             .range = schema::AboveUpTo(0.0, 600.0), .doc = "between the speeds (at most 200 speeds)"});
  a->Number({.key = "duration", .value = &d->duration, .noun = "a duration", .unit = schema::SiUnit("s"),
             .range = schema::AboveUpTo(0.0, 600.0), .doc = "simulated time of each run"});
  a->Number({.key = "small_offset_mm", .value = &d->small_offset, .noun = "an offset", .unit = schema::kMillimetre,
             .range = schema::AboveUpTo(0.0, 20.0), .doc = "the initial lateral offset of the growing-from-small branch"});
  a->Number({.key = "large_offset_mm", .value = &d->large_offset, .noun = "an offset", .unit = schema::kMillimetre,
             .range = schema::AboveUpTo(0.0, 20.0), .doc = "the initial lateral offset of the decaying-from-large branch"});
  a->Check("", [d] {
    if (!(d->to > d->from))
      return fmt::format("expected to_kmh above from_kmh ({} km/h), got {} km/h", 3.6 * d->from, 3.6 * d->to);
    if ((d->to - d->from) / d->step > 199.0 + 1e-9)
      return fmt::format("expected at most 200 speeds, got {:.0f} ({} to {} km/h in steps of {} km/h)",
                         std::floor((d->to - d->from) / d->step + 1e-9) + 1.0, 3.6 * d->from, 3.6 * d->to, 3.6 * d->step);
    if (!(d->large_offset > d->small_offset))
      return fmt::format("expected large_offset_mm above small_offset_mm ({} mm), got {} mm", 1e3 * d->small_offset,
                         1e3 * d->large_offset);
    return std::string();
  });
}

}  // namespace

void DeclareRunFile(schema::Archive* a, RunFileSpec* spec, const std::string* base_dir) {
  cosim::RunSpec& run = spec->run;
  a->Text({.key = "name", .value = &run.name, .doc = "the run's name, written into the results"});
  a->Text({.key = "description", .value = &spec->description, .doc = "free text", .echo_when_empty = false});
  a->Map({.key = "vehicle", .declare = [=](Archive* m) { DeclareVehicle(m, spec, base_dir); }, .required = true,
          .doc = "which vehicle"});
  a->Text({.key = "contact", .value = &run.contact_file, .required = true,
           .doc = "a contact case file (section \"Contact case file\"): profiles, gauge, back-to-back, materials, normal and creep laws; its `sweep`/`conicity` sections are not used",
           .file_base_dir = base_dir, .subsystem_overrides = &spec->contact_overrides});
  a->Map({.key = "track", .declare = [=](Archive* m) { DeclareTrack(m, spec, base_dir); }, .required = true,
          .doc = "which track and how it is modelled"});
  a->Map({.key = "run", .declare = [&run](Archive* m) { DeclareRun(m, &run); }, .required = true, .doc = "how the run goes"});
  a->Map({.key = "vehicle_integrator", .declare = [&run](Archive* m) { DeclareIntegrator(m, &run); },
          .doc = "the vehicle's integrator (CVODE)"});
  a->Map({.key = "critical_speed", .declare = [spec](Archive* m) { DeclareCriticalSpeed(m, &spec->critical_speed); },
          .doc = "the bisection of `ferro critical-speed`"});
  a->Map({.key = "stability_diagram", .declare = [spec](Archive* m) { DeclareStabilityDiagram(m, &spec->stability_diagram); },
          .doc = "the runs of `ferro stability-diagram`"});
}
// clang-format on

RunFileSpec ParseRunFile(const std::string& yaml_text, const std::string& virtual_path, const std::string& base_dir,
                         const std::vector<schema::Override>& overrides, Diagnostics* diagnostics) {
  RunFileSpec out;
  out.run.file = virtual_path;
  out.run.where = SourceLocation{virtual_path, 1, 1};
  schema::ParseAndReadSchema(
      yaml_text, virtual_path, overrides, [&](Archive* a) { DeclareRunFile(a, &out, &base_dir); }, diagnostics,
      &out.sources);
  out.run.vehicle.where = out.sources.Where("vehicle", out.run.where);
  return out;
}

RunFileSpec LoadRunFile(const std::string& path, const std::vector<schema::Override>& overrides,
                        Diagnostics* diagnostics) {
  std::ifstream in(path);
  if (!in) {
    diagnostics->Error(SourceLocation{path, 0, 0}, "", "cannot open the run file");
    return {};
  }
  std::stringstream ss;
  ss << in.rdbuf();
  return ParseRunFile(ss.str(), path, std::filesystem::path(path).parent_path().string(), overrides, diagnostics);
}

cosim::CoupledModel BuildCoupledModel(const RunFileSpec& spec, Diagnostics* diagnostics) {
  cosim::CoupledModel m;
  m.run = spec.run;
  const cosim::RunSpec& run = spec.run;
  // Vehicle.
  MbsSpec mbs = LoadMbsModel(run.vehicle.model_file, spec.vehicle_overrides, diagnostics);
  if (diagnostics->has_errors()) return m;
  m.vehicle = mbs.model;
  m.vehicle_initial = mbs.initial;
  // The bodies a list of the vehicle section names (an unknown name is an error at its line).
  const auto find_bodies = [&](const char* list, const std::vector<std::string>& wanted, std::vector<int>* out) {
    for (size_t i = 0; i < wanted.size(); ++i) {
      const int b = m.vehicle.BodyByName(wanted[i]);
      if (b < 0) {
        std::vector<std::string> names;
        for (const auto& body : m.vehicle.bodies) names.push_back(body.name);
        const auto close = schema::internal::ClosestMatch(wanted[i], names);
        const std::string key = fmt::format("vehicle.{}[{}]", list, i);
        diagnostics->Error(spec.sources.Where(key, run.vehicle.where), key,
                           fmt::format("expected a body of {}, got '{}'{}", run.vehicle.model_file, wanted[i],
                                       close ? fmt::format("; did you mean '{}'?", *close) : std::string()));
        continue;
      }
      out->push_back(b);
    }
  };
  find_bodies("wheelsets", run.vehicle.wheelsets, &m.wheelsets);
  find_bodies("bogie_frames", run.vehicle.bogie_frames, &m.bogie_frames);
  if (!run.vehicle.carbody.empty()) {
    m.carbody = m.vehicle.BodyByName(run.vehicle.carbody);
    if (m.carbody < 0)
      diagnostics->Error(spec.sources.Where("vehicle.carbody", run.vehicle.where), "vehicle.carbody",
                         fmt::format("expected a body of {}, got '{}'", run.vehicle.model_file, run.vehicle.carbody));
  }
  // Contact.
  const ContactCaseSpec contact = LoadContactCase(run.contact_file, spec.contact_overrides, diagnostics);
  if (diagnostics->has_errors()) return m;
  m.contact_geometry = contact::WheelsetTrackGeometry::Build(contact.setup, diagnostics);
  m.contact_parameters = contact.parameters;
  // Track.
  m.track_spec = LoadTrackModel(run.track_file, spec.track_overrides, diagnostics);
  if (diagnostics->has_errors()) return m;
  m.reference.emplace(m.track_spec.geometry, run.rail_axis_depth);
  if (m.track_spec.irregularities.present) {
    m.irregularities = track::IrregularityField::Build(m.track_spec.irregularities, m.reference->s_begin(),
                                                       m.reference->s_end(), diagnostics);
    // The car is placed with its file frame (x along the track) at start_s: the front wheelset
    // starts at start_s + its largest x. Behind it the rails are the design geometry.
    double x_front = -1e300;
    for (int b : m.wheelsets)
      x_front = std::max(x_front, multibody::Position(m.vehicle_initial.q, multibody::BodyIndex(b)).x());
    if (!m.wheelsets.empty() && run.irregularity_run_in > 0.0)
      m.irregularities = m.irregularities.WithRunIn(run.start_s + x_front, run.irregularity_run_in);
  }
  m.track_integrator = m.track_spec.dynamic_analysis.integrator;
  m.track_integrator.time_step = run.track_time_step;
  m.track_integrator.tol_displacement = run.track_tol_displacement;
  m.track_integrator.tol_velocity = run.track_tol_velocity;
  m.track_integrator.max_iterations = run.track_max_iterations;
  m.track_gravity = m.track_spec.dynamic_analysis.present ? m.track_spec.dynamic_analysis.include_gravity : true;
  bool flexible = false;
  for (auto t : run.tracks) flexible = flexible || t == cosim::TrackFlexibility::kFlexible;
  if (flexible) {
    m.track_model = track::TrackModel::Build(m.track_spec, diagnostics);
    if (!m.track_model) return m;
    if (run.extent == cosim::FlexibleTrackExtent::kWindow) {
      std::string why;
      const std::optional<track::TrackSpec> w = track::MakeTravellingWindowSpec(m.track_spec, run.window_length, &why);
      if (!w) {
        diagnostics->Error(spec.sources.Where("track.extent", run.where), "track.extent",
                           fmt::format("expected a track of one track type for extent: window, got a track where {}; "
                                       "hint: use track.extent: whole",
                                       why));
        return m;
      }
      m.window_model = track::TrackModel::Build(*w, diagnostics);
    }
  }
  return m;
}

std::string FormatResolvedRun(const RunFileSpec& spec) {
  RunFileSpec copy = spec;
  const std::string no_base;
  return schema::EchoSchema([&](Archive* a) { DeclareRunFile(a, &copy, &no_base); });
}

}  // namespace ferro::io
