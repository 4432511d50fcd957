#pragma once
// Small coupled models built in code for the co-simulation tests: one wheelset (free, or held
// by primary springs to a frame driven along the track), on a straight track, with conical wheels
// on narrow rails (Klingel's kinematics exact) or S1002 on 60E1 1:40.

#include <algorithm>
#include <cmath>
#include <string>

#include "common/diagnostics.h"
#include "contact/creep.h"
#include "contact/hertz.h"
#include "contact/profile.h"
#include "contact/standard_profiles.h"
#include "cosim/cosimulation.h"
#include "cosim/linear_stability.h"
#include "multibody/mbs_system.h"
#include "track/alignment.h"
#include "track/irregularities.h"
#include "track/track_spec.h"

namespace ferro::cosim::test {

inline constexpr double kConeSlope = 0.05;   // tan γ of the conical wheels
inline constexpr double kRailCrown = 0.005;  // crown radius of the narrow "rails" under the cones, m
inline constexpr double kR0 = 0.46;          // nominal rolling radius, m
inline constexpr double kRailAxisDepth = 0.09105;

inline contact::ProfilePoints ConeProfile() {
  contact::ProfilePoints p;
  p.kind = contact::ProfileKind::kWheel;
  p.source = "cone";
  for (int k = 0; k <= 120; ++k) {
    const double y = -0.06 + 1e-3 * k;
    p.y.push_back(y);
    p.z.push_back(kConeSlope * y);
    p.line.push_back(0);
  }
  return p;
}

inline contact::ProfilePoints NarrowRail() {
  contact::ProfilePoints p;
  p.kind = contact::ProfileKind::kRail;
  p.source = "crown";
  for (int k = -200; k <= 200; ++k) {
    const double t = 1.2 * k / 200.0;
    p.y.push_back(kRailCrown * std::sin(t));
    p.z.push_back(kRailCrown * (std::cos(t) - 1.0));
    p.line.push_back(0);
  }
  return p;
}

/* Cones whose tape circles sit 0.75 m from the axle centre, over rail crowns at ±0.75 m. */
inline contact::WheelsetTrackSetup ConeSetup() {
  contact::WheelsetTrackSetup s;
  s.wheel = {ConeProfile(), ConeProfile()};
  s.rail = {NarrowRail(), NarrowRail()};
  s.nominal_radius = {kR0, kR0};
  s.back_to_back = 1.38;  // flange back (first cone point, y = −0.06): tape circles at ±0.75 m
  s.flange_back = {-0.06, -0.06};
  s.gauge_depth = 0.5e-3;
  const contact::Profile r = contact::Profile::Build(NarrowRail());
  const double y_g = r.Eval(r.FirstCrossingOfHeight(r.z_top() - s.gauge_depth)).y;
  s.gauge = 2.0 * (0.75 + y_g);
  return s;
}

inline contact::WheelsetTrackSetup S1002Setup() {
  contact::WheelsetTrackSetup s;
  s.wheel = {contact::MakeS1002(), contact::MakeS1002()};
  s.rail = {contact::Make60E1(), contact::Make60E1()};
  s.nominal_radius = {kR0, kR0};
  s.back_to_back = 1.360;
  s.flange_back = {-0.070, -0.070};
  s.gauge = 1.435;
  s.gauge_depth = 0.014;
  s.rail_inclination = std::atan(1.0 / 40.0);
  return s;
}

/* A wheelset body named "wheelset" with the given mass (the axle load stands in for a vehicle's
   weight), placed at x = 0 on top of the rails (z = r0). Returns its index. */
inline int AddWheelset(multibody::Model* m, multibody::State* st, double mass) {
  multibody::Body b;
  b.name = "wheelset";
  b.mass = mass;
  b.I_Bcm_B = Eigen::Vector3d(800.0, 120.0, 800.0).asDiagonal();
  b.box_size = Vec3(0.4, 1.5, 0.9);
  m->bodies.push_back(b);
  m->Finalize();
  *st = m->MakeState();
  const int i = m->num_bodies() - 1;
  multibody::Position(st->q, multibody::BodyIndex{i}) = Vec3(0.0, 0.0, kR0);
  return i;
}

/* A coupled model of a free wheelset on a straight rigid track of `length` m. */
inline CoupledModel FreeWheelsetModel(const contact::WheelsetTrackSetup& setup, double mass, double speed,
                                      double duration, double length = 400.0) {
  CoupledModel m;
  m.run.name = "free-wheelset";
  m.run.where = SourceLocation{"<test>", 1, 1};
  m.run.speed = speed;
  m.run.duration = duration;
  m.run.start_s = 10.0;
  m.run.initial_lateral_offset = 2e-3;
  m.run.track_time_step = 1e-3;
  m.run.output_every = 1;
  m.run.vehicle_bdf = true;
  m.run.vehicle_rtol = 1e-7;
  m.run.vehicle_atol = 1e-9;
  m.vehicle.gravity_W = Vec3(0, 0, -9.81);
  const int ws = AddWheelset(&m.vehicle, &m.vehicle_initial, mass);
  m.wheelsets = {ws};
  m.carbody = ws;
  Diagnostics d;
  m.contact_geometry = contact::WheelsetTrackGeometry::Build(setup, &d);
  m.contact_parameters.creep_model = contact::CreepModel::kKalkerLinear;
  m.contact_parameters.friction = 0.3;
  m.track_spec.geometry = track::MakeStraightTrackGeometry(length, 1.5, 0.0, 10.0);
  m.reference.emplace(m.track_spec.geometry, kRailAxisDepth);
  return m;
}

/* Kalker's linear creep coefficients of a cone (transverse curvature 0, rolling radius kR0) on a
   kRailCrown crown under `load` N: the Hertz patch's semi-axes a (rolling), b (lateral), m, and
   f11 = G a b C11, f22 = G a b C22 per wheel, N. */
struct ConeOnCrownCreep {
  double a{0.0}, b{0.0}, f11{0.0}, f22{0.0};
};
inline ConeOnCrownCreep CalcConeOnCrownCreep(const contact::ElasticMaterial& steel, double load) {
  const contact::HertzEllipse e =
      contact::CalcHertzEllipse(0.5 / kR0, 0.5 / kRailCrown, contact::EffectiveModulus(steel, steel));
  ConeOnCrownCreep out;
  e.SemiAxes(load, &out.a, &out.b);
  const contact::KalkerCoefficients c = contact::CalcKalkerCoefficients(out.a / out.b, steel.poisson_ratio);
  const double Gab = steel.shear_modulus() * out.a * out.b;
  out.f11 = Gab * c.c11;
  out.f22 = Gab * c.c22;
  return out;
}

/* The hunting mode of FreeWheelsetModel's conical wheelset (mass m, yaw inertia 800 kg m², cones
   of slope kConeSlope 0.75 m apart on kRailCrown crowns, steel 2.0992e11 Pa, ν 0.28, Kalker's
   linear creep) at V from the linear free wheelset (cosim/linear_stability.h), with f11, f22 of
   the cone-on-crown Hertz patch under half the weight, and the lateral gravitational stiffness
   that model neglects: rolled by φ = λ y / b, the wheelset tilts both normals by φ, and the
   normal forces N = W/2 at contact angles λ ± φ leave 2 N sin φ towards the centre, k_g = W λ / b
   (the yaw one, 2 N λ² r0 = 17 N m/rad here from the contacts' lead and lag, moves σ by 0.3 % and
   is left out). */
inline LinearMode LinearConeWheelsetHunting(double mass, double speed) {
  const double weight = 9.81 * mass, b = 0.75;
  const ConeOnCrownCreep creep = CalcConeOnCrownCreep({2.0992e11, 0.28}, 0.5 * weight);
  WheelsetParameters w;
  w.mass = mass;
  w.yaw_inertia = 800.0;
  w.rolling_radius = kR0;
  w.contact_half_distance = b;
  w.conicity = kConeSlope;
  w.f11 = creep.f11;
  w.f22 = creep.f22;
  LinearSystem sys = FreeWheelsetSystem(w);
  sys.K(0, 0) += weight * kConeSlope / b;
  return CalcHuntingMode(sys, speed);
}

/* Puts `m` on a level left-hand curve: `straight` m, a clothoid of `transition` m into an arc
   of radius R and length `arc` m (rails 1.5 m apart). Returns false with the diagnostics. */
inline bool PutOnCurve(CoupledModel* m, double straight, double transition, double R, double arc, Diagnostics* d) {
  track::AlignmentSpec a;
  a.rail_distance = 1.5;
  a.sample_spacing = 1.0;
  track::HorizontalElementSpec first, clothoid, circle;
  first.length = straight;
  clothoid.kind = track::HorizontalElementSpec::Kind::kTransition;
  clothoid.length = transition;
  clothoid.has_start_radius = true;
  clothoid.has_end_radius = true;
  clothoid.end_radius = R;
  circle.kind = track::HorizontalElementSpec::Kind::kArc;
  circle.length = arc;
  circle.radius = R;
  a.horizontal = {first, clothoid, circle};
  if (!track::MakeAlignmentTrackGeometry(a, &m->track_spec.geometry, d)) return false;
  m->reference.emplace(m->track_spec.geometry, kRailAxisDepth);
  return true;
}

/* A vertical profile z = a sin(2π s/λ) on both rails over [0, length], sampled every 5 mm and
   faded in over 2 m from s = 0. */
inline track::IrregularityField SineVerticalProfile(double amplitude, double wavelength, double length) {
  track::IrregularitySetSpec spec;
  spec.present = true;
  spec.taper_length = 2.0;
  track::MeasuredIrregularitySpec r;
  r.component = track::IrregularityComponent::kVerticalProfile;
  const int n = static_cast<int>(length / 0.005);
  for (int k = 0; k <= n; ++k) {
    r.s.push_back(0.005 * k);
    r.value.push_back(amplitude * std::sin(2.0 * M_PI * r.s.back() / wavelength));
  }
  spec.measured.push_back(r);
  Diagnostics d;
  return track::IrregularityField::Build(spec, 0.0, length, &d);
}

/* Lateral displacement record of wheelset 0. */
class LateralRecorder final : public RunObserver {
 public:
  std::vector<double> t, y, yaw, q_left;
  bool OnFrame(const RunFrame& f) override {
    t.push_back(f.t);
    y.push_back((*f.wheelsets)[0].y);
    yaw.push_back((*f.wheelsets)[0].yaw);
    q_left.push_back((*f.wheels)[0].Q);
    return true;
  }
};

}  // namespace ferro::cosim::test

#include "../track/paper_validation_spec.h"

namespace ferro::cosim::test {

/* The same wheelset on the paper's validation track (literature damping), shortened to
   `length` m and integrated whole; `stiffness_scale` multiplies every stiffness of the track
   (rails' and sleepers' E and G, pads, foundations) and its damping, so that the track tends to
   a rigid one as the scale grows. */
inline CoupledModel FlexibleWheelsetModel(const contact::WheelsetTrackSetup& setup, double mass, double speed,
                                          double duration, double length, double stiffness_scale, double dt) {
  CoupledModel m = FreeWheelsetModel(setup, mass, speed, duration, length);
  m.run.track_time_step = dt;
  m.run.output_every = std::max(1, static_cast<int>(std::lround(1e-3 / dt)));
  m.run.vehicle_bdf = false;
  m.run.vehicle_rtol = 1e-6;
  m.run.vehicle_atol = 1e-8;
  m.run.extent = FlexibleTrackExtent::kWholeTrack;
  // The impact-velocity floor these tests were measured with (the library's default was 0.01
  // m/s then; it is 1 m/s now, as in the shipped contact files).
  m.contact_parameters.normal.min_impact_velocity = 0.01;
  track::TrackSpec spec = track::testing::MakePaperValidationSpec(length, 0.5 * length);
  track::testing::SetLiteratureDamping(&spec);
  spec.static_loads.clear();
  for (auto& [name, r] : spec.rail_types) {
    r.section.E *= stiffness_scale;
    r.section.G *= stiffness_scale;
  }
  for (auto& [name, g] : spec.sleeper_geometries)
    for (track::BeamSectionSpec* s : {&g.start, &g.middle, &g.end}) {
      s->E *= stiffness_scale;
      s->G *= stiffness_scale;
    }
  for (auto& [name, st] : spec.sleeper_types) {
    st.pad.stiffness *= stiffness_scale;
    st.pad.damping *= std::sqrt(stiffness_scale);
  }
  for (auto& [name, f] : spec.foundation_types) {
    f.support.stiffness *= stiffness_scale;
    f.support.damping *= std::sqrt(stiffness_scale);
  }
  m.track_spec = spec;
  m.reference.emplace(m.track_spec.geometry, kRailAxisDepth);
  Diagnostics d;
  m.track_model = track::TrackModel::Build(m.track_spec, &d);
  m.track_integrator.time_step = dt;
  m.track_integrator.tol_displacement = 1e-9;
  m.track_integrator.tol_velocity = 1e-9 * 0.5 / (0.25 * dt);
  m.track_integrator.max_iterations = 30;
  return m;
}

}  // namespace ferro::cosim::test
