#pragma once
/// @file Results of a vehicle–track run, written as the run goes (docs/cosim.md §4): CSV time
/// histories flushed at every row (an interrupted run keeps everything so far), VTK series of
/// the vehicle (and of the FE track), and summary.json with the hunting metrics at the end.
///
/// Folder layout (one per track model): wheelsets.csv, wheels.csv, axles.csv, carbody.csv,
/// rails.csv (the rail under each wheel; on the FE track also the pad and foundation forces of
/// the sleeper nearest to it), summary.json, vehicle/ (bodies, forces, energy CSV and VTK of the multibody
/// writer), track/ (VTK series of the FE track, flexible runs).

#include <array>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "cosim/cosimulation.h"
#include "cosim/run_assessment.h"
#include "results/dynamic_results.h"
#include "results/mbs_results.h"
#include "results/result_files.h"

namespace ferro::results {

class RunResultWriter final : public cosim::RunObserver {
 public:
  /// `parameters`: those the run is made with (speed, duration, skip time, VTK). `label`:
  /// "flexible" or "rigid" (in summary.json). `progress`: print a progress line on stderr (time,
  /// position, ETA).
  /// kAppend: continue the files of an interrupted run in `dir` (RestoreState, from its
  /// checkpoint, cuts them back to the checkpoint's last line; no headers are written).
  RunResultWriter(const cosim::CoupledModel& model, const cosim::RunParameters& parameters, const std::string& dir,
                  const std::string& label, bool progress, ResultFileMode mode = ResultFileMode::kNew);
  ~RunResultWriter() override;
  RunResultWriter(const RunResultWriter&) = delete;
  RunResultWriter& operator=(const RunResultWriter&) = delete;

  bool OnFrame(const cosim::RunFrame& frame) override;
  /// Everything gathered so far (histories, maxima, file sizes, the vehicle and track writers'
  /// state) for a checkpoint, and back.
  void SaveState(const std::string& prefix, StateArchive* archive) const override;
  void RestoreState(const std::string& prefix, const StateArchive& archive) override;

  /// Writes summary.json and returns its text: hunting metrics per wheelset after skip_time (with
  /// the verdict's basis and σ), the maxima after skip_time of Y/Q, ΣY, ΔQ/Q and the carbody
  /// accelerations, per wheel Q0, max Q, max |Y|, max Tγ, per axle the static load P and the
  /// Prud'homme limit 10 kN + P/3, the checks against the limits (Nadal Y/Q ≤ 0.8, unloading
  /// ΔQ/Q ≤ 0.6, |ΣY| ≤ 10 kN + P/3) and the outcome (docs/cosim.md §4); and the EN 14363 and
  /// EN 12299 assessment of the recorded histories (sections `en14363`, `en12299`; their files,
  /// results/assessment_results.h).
  std::string Finish(const cosim::RunOutcome& outcome);

  /// The lateral displacement history of wheelset k.
  const std::vector<double>& times() const { return t_; }
  const std::vector<double>& lateral(int k) const { return y_[static_cast<size_t>(k)]; }

 private:
  const cosim::CoupledModel& model_;
  cosim::RunParameters parameters_;
  std::string dir_;
  std::string label_;
  bool flexible_{false};  ///< label_ is "flexible": the FE track, whose rails and sleepers are written
  bool progress_{false};
  std::FILE* wheelsets_{nullptr};
  std::FILE* wheels_{nullptr};
  std::FILE* axles_{nullptr};
  std::FILE* carbody_{nullptr};
  std::FILE* rails_{nullptr};
  std::unique_ptr<MbsResultWriter> vehicle_writer_{};
  std::unique_ptr<VtkSeriesWriter> track_vtk_{};
  std::vector<double> track_vtk_times_{};  // of the frames before the checkpoint a run continues from
  cosim::RunHistoryRecorder history_;
  std::vector<double> t_{};
  std::vector<std::vector<double>> y_{};
  Vec3 carbody_points_[3]{};  // front bogie centre, centre, rear bogie centre (carbody frame)
  double max_y_q_{0.0}, max_sum_y_{0.0}, max_dq_q_{0.0}, min_dq_q_{0.0}, max_ay_{0.0}, max_az_{0.0};
  double t_max_y_q_{0.0};
  /* Per wheel w = 2k + side, after skip_time (the static load Q0 from the first frame). */
  struct WheelMaxima {
    double q0{0.0};               // N
    double max_q{0.0};            // N
    double max_abs_y{0.0};        // N
    double max_tgamma{0.0};       // N
    double max_y_q{0.0};          // −
    double t_max_y_q{0.0};        // s
    double max_unloading{0.0};    // max −ΔQ/Q, −
    double t_max_unloading{0.0};  // s
  };
  /* Per axle k, after skip_time. */
  struct AxleMaxima {
    double max_abs_sum_y{0.0};    // N
    double t_max_abs_sum_y{0.0};  // s
  };
  /* Per wheel, after skip_time: the track's loads under it (rails.csv's columns; docs/cosim.md §4). */
  struct TrackLoadMaxima {
    double max_deflection{0.0};       // largest downward rail deflection −u_z under the wheel, m
    double max_pad_vertical{0.0};     // largest rail-seat load of the nearest sleeper's pad, N
    double max_abs_pad_lateral{0.0};  // largest |lateral pad force| there, N
    double max_foundation{0.0};       // largest foundation force of that sleeper, N
  };
  std::vector<TrackLoadMaxima> track_load_max_{};  // (2 n_wheelsets)
  bool track_load_partial_{false};                 // resumed from a checkpoint written before they were recorded
  std::vector<WheelMaxima> wheel_max_{};           // (2 n_wheelsets)
  std::vector<AxleMaxima> axle_max_{};             // (n_wheelsets)
  long counted_frames_{0};                         // frames at or after skip_time
  double wall_start_{0.0};
  double progress_start_fraction_{0.0};  // of the duration, when this process took the run up
  double last_progress_{-1.0};
  long frames_{0};
};

}  // namespace ferro::results
