// ferro._core: the compiled half of the Python module `ferro`. It exposes the analyses of
// analyses/analyses.h (the same calls the CLI makes) on loaded models; the pure-Python package
// (python/ferro/) turns the result files into numpy arrays and pandas DataFrames.
//
// Conventions:
//  - Input problems raise ferro.ModelError (python/ferro/errors.py) with one entry per
//    diagnostic: file, line, column, key, message. Numerical failures raise
//    ferro.NumericalError, other library errors ferro.FerroError.
//  - Every run releases the GIL; the progress callback re-acquires it. A callback that returns
//    False, raises, or a Ctrl-C (SIGINT) stops the run at its next output; the exception is then
//    raised from the run call.
//  - Units are SI (s, m, N, rad) unless a name carries its unit (speed_kmh).

#include <chrono>
#include <exception>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include <pybind11/functional.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "common/diagnostics.h"
#include "common/error.h"
#include "contact/contact_geometry.h"
#include "analyses/analyses.h"
#include "io/contact_case_file.h"
#include "results/contact_results.h"
#include "results/critical_speed_results.h"
#include "io/model_file_reference.h"
#include "io/run_file.h"
#include "results/test_zone.h"
#include "io/track_model_file.h"

namespace py = pybind11;

namespace ferro::python {
namespace {

/* Input problems with their diagnostics, turned into ferro.ModelError by the translator. */
class DiagnosticsError : public InputError {
 public:
  explicit DiagnosticsError(const Diagnostics& d) : InputError(d.Format()), items_(d.items()) {}
  const std::vector<Diagnostic>& items() const { return items_; }

 private:
  std::vector<Diagnostic> items_;
};

void ThrowIfErrors(const Diagnostics& d) {
  if (d.has_errors()) throw DiagnosticsError(d);
}

py::list DiagnosticList(const std::vector<Diagnostic>& items) {
  py::list out;
  for (const Diagnostic& d : items) {
    py::dict e;
    e["severity"] = d.severity == Diagnostic::Severity::kError ? "error" : "warning";
    e["file"] = d.where.file;
    e["line"] = d.where.line;
    e["column"] = d.where.column;
    e["key"] = d.key_path;
    e["message"] = d.message;
    out.append(e);
  }
  return out;
}

py::object ErrorsModule() { return py::module_::import("ferro.errors"); }

analyses::ModelSource Source(const std::string& path, const std::optional<std::string>& text,
                             const std::string& base_dir) {
  return {path, text, base_dir};
}

std::vector<schema::Override> Overrides(const std::vector<std::string>& arguments) {
  Diagnostics d;
  auto overrides = schema::ParseOverrideArguments(arguments, &d);
  ThrowIfErrors(d);
  return overrides;
}

/* The warnings of a load, kept on the loaded model (Python shows them with warnings.warn). */
std::vector<Diagnostic> Warnings(const Diagnostics& d) {
  std::vector<Diagnostic> out;
  for (const Diagnostic& item : d.items())
    if (item.severity == Diagnostic::Severity::kWarning) out.push_back(item);
  return out;
}

/* A loaded model and the warnings its reading gave. */
template <class T>
struct Loaded {
  std::string path;
  std::unique_ptr<T> value;
  std::vector<Diagnostic> warnings;
};
/* Parses the overrides and calls `load(overrides, diagnostics)`, which returns the unique_ptr of
   an io::Load… function; its errors become one DiagnosticsError, its warnings stay on the result. */
template <class LoadFn>
auto Load(const std::string& path, const std::vector<std::string>& overrides, LoadFn load) {
  const std::vector<schema::Override> parsed = Overrides(overrides);
  Diagnostics d;
  auto value = load(parsed, &d);
  ThrowIfErrors(d);
  using T = typename decltype(value)::element_type;
  return Loaded<T>{path, std::move(value), Warnings(d)};
}

using LoadedTrack = Loaded<analyses::LoadedTrack>;
using LoadedMbs = Loaded<io::MbsSpec>;
using LoadedContact = Loaded<analyses::LoadedContactCase>;
using LoadedRunModel = Loaded<analyses::LoadedRun>;

/* Calls the Python progress callback with the GIL held, at most every `interval` s of wall time
   (and always at the last call), and checks for Ctrl-C. A callback that raises or returns False
   stops the run; its exception is kept to be raised once the run has returned. */
class Progress {
 public:
  explicit Progress(py::object callback, double interval = 0.1) : callback_(std::move(callback)), interval_(interval) {}

  bool Report(double done, double total, bool force = false) {
    const auto now = std::chrono::steady_clock::now();
    if (!force && std::chrono::duration<double>(now - last_).count() < interval_) return true;
    last_ = now;
    py::gil_scoped_acquire gil;
    if (PyErr_CheckSignals() != 0) {
      error_ = std::make_unique<py::error_already_set>();
      return false;
    }
    if (callback_.is_none()) return true;
    try {
      const py::object r = callback_(done, total);
      return r.is_none() || r.cast<bool>();
    } catch (py::error_already_set& e) {
      error_ = std::make_unique<py::error_already_set>(std::move(e));
      return false;
    }
  }
  /* With the GIL held: raises the callback's exception or Ctrl-C, if any. */
  void RethrowIfStopped() {
    if (error_) {
      std::unique_ptr<py::error_already_set> e = std::move(error_);
      throw *e;
    }
  }
  ~Progress() {
    // A kept Python exception must be released with the GIL held.
    if (error_) {
      py::gil_scoped_acquire gil;
      error_.reset();
    }
  }

 private:
  py::object callback_;
  double interval_;
  std::chrono::steady_clock::time_point last_{};
  std::unique_ptr<py::error_already_set> error_{};
};

/* A run observer that reports simulated time t of t_end. */
class ProgressObserver final : public cosim::RunObserver {
 public:
  ProgressObserver(Progress* progress, double t_end) : progress_(progress), t_end_(t_end) {}
  bool OnFrame(const cosim::RunFrame& frame) override {
    return progress_->Report(frame.t, t_end_, frame.t >= t_end_ - 1e-12);
  }

 private:
  Progress* progress_;
  double t_end_;
};

analyses::TrackChoice ParseTrackChoice(const std::string& s) {
  if (s == "file") return analyses::TrackChoice::kFile;
  if (s == "flexible") return analyses::TrackChoice::kFlexible;
  if (s == "rigid") return analyses::TrackChoice::kRigid;
  if (s == "both") return analyses::TrackChoice::kBoth;
  throw InputError("track: expected one of {file, flexible, rigid, both}, got '" + s + "'");
}

analyses::DeploymentChoice ParseDeploymentChoice(const std::string& s) {
  if (s == "file") return analyses::DeploymentChoice::kFile;
  if (s == "in_process") return analyses::DeploymentChoice::kInProcess;
  if (s == "mapped") return analyses::DeploymentChoice::kMapped;
  throw InputError("deployment: expected one of {file, in_process, mapped}, got '" + s + "'");
}

/* A wheel off its rail comes from the input (a sweep range beyond the profiles), as in the CLI. */
[[noreturn]] void RethrowAsInput(const contact::NoContactError& e, const std::string& path, const char* key) {
  Diagnostics d;
  d.Error({path, 0, 0}, key, std::string(e.what()) + "; expected a range the wheel profiles can reach on these rails");
  throw DiagnosticsError(d);
}

py::dict ContactSummary(const results::ContactRunSummary& s) {
  py::dict out;
  out["steps"] = s.steps;
  out["contacts"] = s.contacts;
  out["wall_seconds"] = s.seconds;
  out["text"] = s.text;
  return out;
}

}  // namespace
}  // namespace ferro::python

PYBIND11_MODULE(_core, m) {
  using namespace ferro;
  using namespace ferro::python;
  m.doc() = "The compiled core of ferro (use the package `ferro`, not this module).";
  m.attr("version") = FERRO_VERSION;
  m.attr("cli_path") = FERRO_CLI_PATH;

  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const DiagnosticsError& e) {
      const py::object error = ErrorsModule().attr("ModelError")(e.what(), DiagnosticList(e.items()));
      PyErr_SetObject(error.get_type().ptr(), error.ptr());
    } catch (const InputError& e) {
      // Messages already formatted "file:line:col: error: key: ..." are parsed by ModelError.
      const py::object error = ErrorsModule().attr("ModelError")(e.what());
      PyErr_SetObject(error.get_type().ptr(), error.ptr());
    } catch (const NumericalError& e) {
      PyErr_SetString(ErrorsModule().attr("NumericalError").ptr(), e.what());
    } catch (const Error& e) {
      PyErr_SetString(ErrorsModule().attr("FerroError").ptr(), e.what());
    }
  });

  py::class_<LoadedTrack>(m, "TrackModel")
      .def_property_readonly("resolved", [](const LoadedTrack& t) { return t.value->resolved; })
      .def_property_readonly("warnings", [](const LoadedTrack& t) { return DiagnosticList(t.warnings); })
      .def_property_readonly("has_dynamic_analysis",
                             [](const LoadedTrack& t) { return t.value->spec.dynamic_analysis.present; });
  py::class_<LoadedMbs>(m, "MultibodyModel")
      .def_property_readonly("resolved", [](const LoadedMbs& t) { return t.value->resolved; })
      .def_property_readonly("warnings", [](const LoadedMbs& t) { return DiagnosticList(t.warnings); })
      .def_property_readonly("t_end", [](const LoadedMbs& t) { return t.value->simulation.t_end; });
  py::class_<LoadedContact>(m, "ContactCase")
      .def_property_readonly("resolved",
                             [](const LoadedContact& t) { return io::FormatResolvedContactCase(t.value->spec); })
      .def_property_readonly("warnings", [](const LoadedContact& t) { return DiagnosticList(t.warnings); });
  py::class_<LoadedRunModel>(m, "RunModel")
      .def_property_readonly("resolved", [](const LoadedRunModel& t) { return io::FormatResolvedRun(t.value->spec); })
      .def_property_readonly("warnings", [](const LoadedRunModel& t) { return DiagnosticList(t.warnings); })
      .def_property_readonly("tracks",
                             [](const LoadedRunModel& t) {
                               std::vector<std::string> labels;
                               for (auto f : t.value->model.run.tracks) labels.emplace_back(analyses::TrackLabel(f));
                               return labels;
                             })
      .def_property_readonly("duration", [](const LoadedRunModel& t) { return t.value->model.run.duration; });

  // Loading: `path` names the model in messages (and is read when `text` is None); relative
  // file names in `text` resolve against `base_dir`; `overrides` are "key.path=value" as --set.
  const auto load_args = [](auto load) {
    return [load](const std::string& path, std::optional<std::string> text, const std::string& base_dir,
                  const std::vector<std::string>& overrides) {
      return Load(path, overrides, [&](const std::vector<schema::Override>& parsed, Diagnostics* d) {
        return load(Source(path, text, base_dir), parsed, d);
      });
    };
  };
  m.def("load_track", load_args(analyses::LoadTrackFile), py::arg("path"), py::arg("text"), py::arg("base_dir"),
        py::arg("overrides"));
  m.def("load_mbs", load_args(analyses::LoadMbsFile), py::arg("path"), py::arg("text"), py::arg("base_dir"),
        py::arg("overrides"));
  m.def("load_contact", load_args(analyses::LoadContactCaseFile), py::arg("path"), py::arg("text"), py::arg("base_dir"),
        py::arg("overrides"));
  m.def(
      "load_run",
      [](const std::string& path, std::optional<std::string> text, const std::string& base_dir,
         const std::vector<std::string>& overrides, const std::string& track, const std::string& deployment) {
        return Load(path, overrides, [&](const std::vector<schema::Override>& parsed, Diagnostics* d) {
          // Building the coupled model (FE track assembly) takes a while: let other threads run.
          py::gil_scoped_release release;
          return analyses::LoadRunAndModel(Source(path, text, base_dir), parsed, ParseTrackChoice(track),
                                           ParseDeploymentChoice(deployment), d);
        });
      },
      py::arg("path"), py::arg("text"), py::arg("base_dir"), py::arg("overrides"), py::arg("track"),
      py::arg("deployment"));
  m.def("model_kind", [](const std::string& yaml_text) {
    switch (io::DetectModelFileKind(yaml_text)) {
      case io::ModelFileKind::kTrack: return "track";
      case io::ModelFileKind::kMultibody: return "mbs";
      case io::ModelFileKind::kContactCase: return "contact";
      case io::ModelFileKind::kRun: return "run";
    }
    return "track";
  });

  // Analyses: each writes the CLI's result files into `out_dir` and returns a dict of the
  // numbers it printed; the Python package reads the files into tables.
  m.def(
      "track_static",
      [](const LoadedTrack& model, const std::string& out_dir) {
        analyses::TrackStaticRun r;
        {
          py::gil_scoped_release release;
          r = analyses::RunTrackStatic(*model.value, out_dir);
        }
        py::dict out;
        out["nodes"] = r.num_nodes;
        out["dofs"] = r.num_dofs;
        out["beams"] = r.num_beams;
        out["springs"] = r.num_springs;
        out["build_seconds"] = r.build_seconds;
        out["relative_residual"] = r.solution.residual_norm;
        return out;
      },
      py::arg("model"), py::arg("out_dir"));
  m.def(
      "track_dynamic",
      [](const LoadedTrack& model, const std::string& out_dir, py::object progress) {
        Progress p(std::move(progress));
        analyses::TrackDynamicRun r;
        {
          py::gil_scoped_release release;
          r = analyses::RunTrackDynamic(model.path, *model.value, out_dir, nullptr,
                                        [&](long i, long n, double) { return p.Report(i, n, i == n); });
        }
        p.RethrowIfStopped();
        return r.summary_json;
      },
      py::arg("model"), py::arg("out_dir"), py::arg("progress"));
  m.def(
      "mbs",
      [](LoadedMbs& model, const std::string& out_dir, py::object progress) {
        Progress p(std::move(progress));
        const double t_end = model.value->simulation.t_end;
        analyses::MbsRun r;
        {
          py::gil_scoped_release release;
          r = analyses::RunMbs(model.value.get(), out_dir, [&](const multibody::OutputSample& s, double) {
            return p.Report(s.state->t, t_end, s.state->t >= t_end - 1e-12);
          });
        }
        p.RethrowIfStopped();
        py::dict out;
        out["static_solved"] = r.static_solved;
        out["static_converged"] = r.static_result.converged;
        out["samples"] = r.samples;
        out["rhs_evaluations"] = r.rhs_evaluations;
        out["wall_seconds"] = r.wall_seconds;
        return out;
      },
      py::arg("model"), py::arg("out_dir"), py::arg("progress"));
  // A wheel off its rail in a sweep is reported at the key of the range that put it there.
  const auto contact_analysis = [](auto analysis, const char* range_key) {
    return [analysis, range_key](const LoadedContact& c, const std::string& out_dir) {
      results::ContactRunSummary s;
      try {
        py::gil_scoped_release release;
        analyses::MakeOutputDirectory(out_dir);
        s = analysis(c.value->spec, c.value->geometry, out_dir);
      } catch (const contact::NoContactError& e) {
        RethrowAsInput(e, c.path, range_key);
      }
      return ContactSummary(s);
    };
  };
  m.def("contact", contact_analysis(results::RunContactSweep, "sweep.lateral_mm"), py::arg("case"), py::arg("out_dir"));
  m.def("conicity", contact_analysis(results::RunConicity, "conicity.lateral_range_mm"), py::arg("case"),
        py::arg("out_dir"));
  m.def(
      "run",
      [](const LoadedRunModel& model, const std::string& out_dir, py::object progress, const std::string& executable,
         bool force, bool resume) {
        Progress p(std::move(progress));
        ProgressObserver observer(&p, model.value->model.run.duration);
        std::vector<std::tuple<std::string, bool, std::string>> runs;
        {
          py::gil_scoped_release release;
          analyses::RunOnEveryTrack(
              *model.value, out_dir, false, {executable}, &observer,
              [&](const std::string& label, const cosim::RunOutcome& outcome, const std::string& summary) {
                runs.emplace_back(label, outcome.completed, summary);
              },
              force, resume);
        }
        p.RethrowIfStopped();
        return runs;
      },
      py::arg("model"), py::arg("out_dir"), py::arg("progress"), py::arg("executable"), py::arg("force") = false,
      py::arg("resume") = false);
  m.def(
      "critical_speed",
      [](const LoadedRunModel& model, const std::string& out_dir, py::object progress, const std::string& executable) {
        Progress p(std::move(progress));
        ProgressObserver observer(&p, model.value->spec.critical_speed.duration);
        std::vector<std::pair<std::string, cosim::CriticalSpeedSearch>> searches;
        {
          py::gil_scoped_release release;
          searches = analyses::RunCriticalSpeedSearches(*model.value, out_dir, {executable}, &observer, nullptr);
        }
        p.RethrowIfStopped();
        py::list out;
        for (const auto& [label, s] : searches) {
          py::dict d;
          d["track"] = label;
          d["found"] = s.found();
          d["critical_speed_kmh"] = s.found() ? py::cast(3.6 * s.critical_speed()) : py::none();
          d["highest_stable_kmh"] = 3.6 * s.highest_stable;
          d["note"] = s.found() ? std::string() : results::CriticalSpeedNote(s);
          out.append(d);
        }
        return out;
      },
      py::arg("model"), py::arg("out_dir"), py::arg("progress"), py::arg("executable"));
  m.def(
      "test_zone",
      [](const std::vector<std::string>& runs, const std::string& out_dir, const std::string& track) {
        const results::TestZone zone = results::AssessTestZone(runs, track);
        results::WriteTestZone(zone, out_dir);
        return zone.all_pass;
      },
      py::arg("runs"), py::arg("out_dir"), py::arg("track"));
  m.def(
      "stability_diagram",
      [](const LoadedRunModel& model, const std::string& out_dir, py::object progress, const std::string& executable) {
        Progress p(std::move(progress));
        ProgressObserver observer(&p, model.value->spec.stability_diagram.duration);
        std::vector<std::pair<std::string, cosim::StabilityDiagram>> diagrams;
        {
          py::gil_scoped_release release;
          // Without a progress callback the runs of a speed go two at a time, as on the command line.
          diagrams = analyses::RunStabilityDiagrams(*model.value, out_dir, {executable},
                                                    progress.is_none() ? nullptr : &observer, nullptr);
        }
        p.RethrowIfStopped();
        const auto kmh = [](double v) { return std::isnan(v) ? py::none() : py::cast(3.6 * v); };
        py::list out;
        for (const auto& [label, d] : diagrams) {
          py::dict e;
          e["track"] = label;
          e["linear_critical_speed_kmh"] = kmh(d.linear_critical_speed);
          e["nonlinear_critical_speed_kmh"] = kmh(d.nonlinear_critical_speed);
          e["speeds"] = static_cast<int>(d.points.size());
          out.append(e);
        }
        return out;
      },
      py::arg("model"), py::arg("out_dir"), py::arg("progress"), py::arg("executable"));
}
