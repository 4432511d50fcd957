#pragma once
/// @file Results of a multibody run (`ferro mbs`), written as the run goes (one line per
/// communication time, flushed, so a long run can be watched and an interrupted run keeps
/// what it computed):
///   bodies.csv   t; per body: x y z (m, cm in W), roll pitch yaw (rad, R = Rz Ry Rx),
///                vx vy vz (m/s, W), wx wy wz (rad/s, W), ax ay az (m/s², W),
///                alphax alphay alphaz (rad/s², W)
///   forces.csv   t; per element: force (N or N m), deflection (m), energy (J), power (W dissipated)
///   joints.csv   t; per joint: fx fy fz (N), mx my mz (N m): reaction on body_j at the joint, W
///   energy.csv   t, kinetic, gravity, elastic, total, dissipated, external_work, balance
///                (= total + dissipated − external_work, constant in an exact solution),
///                constraint_violation (max |Φ|, m or rad)
///   vtk/mbs_NNNNN.vtk + mbs.pvd  legacy-ASCII polydata: bodies as boxes, force elements as
///                lines, one file per written step and a ParaView collection with the times.
///   summary.json the resolved settings, counts, wall time and final energy balance.

#include <cstdio>
#include <string>
#include <vector>

#include "common/state_archive.h"
#include "results/result_files.h"
#include "multibody/mbs_simulator.h"

namespace ferro::results {

class MbsResultWriter {
 public:
  /// Opens the CSV files in `out_dir` (which must exist) and writes their headers.
  /// @throws Error if a file cannot be created.
  /// kAppend: the files of an earlier run, continued from a checkpoint (RestoreState; no headers).
  MbsResultWriter(const multibody::Model& model, const std::string& out_dir, int vtk_every,
                  ResultFileMode mode = ResultFileMode::kNew);
  ~MbsResultWriter();
  MbsResultWriter(const MbsResultWriter&) = delete;
  MbsResultWriter& operator=(const MbsResultWriter&) = delete;

  /// Writes one communication time and flushes; a VTK frame every vtk_every samples.
  void Write(const multibody::OutputSample& sample);
  /// Writes one communication time and flushes; a VTK frame when `vtk_frame` (and vtk_every > 0),
  /// for callers whose VTK cadence is not a multiple of their CSV rows (a coupled run).
  void Write(const multibody::OutputSample& sample, bool vtk_frame);
  /// Writes mbs.pvd and summary.json (`extra_json` members are inserted verbatim, e.g.
  /// "\"wall_time_s\": 1.2") and closes the files.
  void Finish(const std::string& resolved_yaml, const std::string& extra_json);

  int samples() const { return samples_; }

  /// What was written so far (file sizes, VTK frames, energy-balance extremes) for a checkpoint,
  /// and back: RestoreState cuts the files to the checkpoint's sizes.
  void SaveState(const std::string& prefix, StateArchive* archive) const;
  void RestoreState(const std::string& prefix, const StateArchive& archive);

 private:
  void WriteVtk(const multibody::OutputSample& sample, const std::string& path) const;
  const multibody::Model& model_;
  std::string dir_;
  int vtk_every_{1};
  std::FILE* bodies_{nullptr};
  std::FILE* forces_{nullptr};
  std::FILE* joints_{nullptr};
  std::FILE* energy_{nullptr};
  int samples_{0};
  std::vector<std::pair<double, std::string>> vtk_files_{};
  double first_balance_{0.0};
  double max_balance_drift_{0.0};
  double max_violation_{0.0};
  double last_t_{0.0};
};

}  // namespace ferro::results
