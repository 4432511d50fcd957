#pragma once
/// @file The multibody model file (YAML): bodies, joints, force elements, subsystems and the
/// simulation settings (docs/model-format.md, "Multibody model files"). Its schema is declared
/// once (DeclareMbsModel, schema/schema.h): the reader, the `--set` overrides, the resolved echo and
/// the key reference come from it. The file is read into a multibody::ModelSpec (the subsystem
/// files its instances use read alongside), which multibody::Model::Build compiles into the
/// model and its assembled initial State.
///
/// Positions, axes and frames are written in the frame of the file (the world for the
/// assembly file, the subsystem's own frame for a subsystem file) at the assembled
/// configuration; Model::Build places the subsystem instances and computes the body-fixed frames.
///
/// Every problem goes to a Diagnostics object as
///   <file>:<line>:<col>: error: <key.path>: <what>; expected <x>, got <y>[; hint: <h>]
/// and reading goes on, so that one run lists all of them (docs/style.md §5). The checks of
/// Model::Build (undefined bodies and subsystems, inertia, orthonormal frames, redundant joints)
/// cite the line of the offending key.

#include <string>
#include <vector>

#include "common/diagnostics.h"
#include "schema/override.h"
#include "schema/schema.h"
#include "multibody/mbs_simulator.h"
#include "multibody/mbs_system.h"
#include "multibody/model_spec.h"

namespace ferro::io {

/// A multibody model read from file, ready to run.
struct MbsSpec {
  multibody::ModelSpec spec{};  ///< the files as read (subsystem files included).
  multibody::Model model{};
  multibody::State initial{};  ///< assembled (Φ = 0, Φ̇ = 0) at t = 0.
  multibody::SimulationConfig simulation{};
  bool static_equilibrium{false};  ///< solve the rest position before the run.
  int vtk_every{1};                ///< write VTK every N output steps (0 = none).
  /// The resolved model as a model file (echo): instances expanded, world coordinates at the
  /// assembled configuration, defaults written; reading it back gives the same model.
  std::string resolved{};
};

/// The schema of the assembly file: gravity, the keys of every model file, simulation.
void DeclareMbsModel(schema::Archive* a, multibody::ModelSpec* spec);
/// The schema of a subsystem file: bodies, joints, force elements, subsystems, instances.
void DeclareMbsSubsystem(schema::Archive* a, multibody::ModelFileSpec* file);

/// Reads, parses and validates the model file at `path`; subsystem files are resolved against
/// the folder of the file that names them. `overrides` apply to the main file only.
/// @returns the spec, meaningful only if !diagnostics->has_errors().
MbsSpec LoadMbsModel(const std::string& path, const std::vector<schema::Override>& overrides, Diagnostics* diagnostics);

/// Same from a string: `virtual_path` names it in messages; subsystem files are resolved
/// against `base_dir` (the current directory if empty).
MbsSpec ParseMbsModel(const std::string& yaml_text, const std::string& virtual_path, const std::string& base_dir,
                      const std::vector<schema::Override>& overrides, Diagnostics* diagnostics);

/// The compiled model as a model file (multibody::ResolvedSpec echoed with DeclareMbsModel),
/// closed by a comment line counting its bodies, joints and elements.
std::string FormatResolvedMbsModel(const multibody::Model& model, const multibody::State& initial,
                                   const multibody::SimulationSpec& simulation);

}  // namespace ferro::io
