#pragma once
/// @file The key reference of every model file, generated from the declared schemas
/// (schema/schema.h) and committed in docs/model-format.md between markers; a test fails when the
/// committed text is stale.

#include <string>
#include <vector>

namespace ferro::io {

struct KeyReference {
  std::string id{};        ///< marker id in docs/model-format.md, e.g. "run-file"
  std::string markdown{};  ///< the tables
};

/// One entry per model-file schema.
std::vector<KeyReference> ModelFileKeyReferences();

/// The four kinds of model file.
enum class ModelFileKind { kTrack, kMultibody, kContactCase, kRun };

/// The kind of a model file from its top-level keys: `bodies` (or `subsystems`) a multibody
/// model, `wheelset` a contact case, `vehicle` a run file, anything else a track model (whose
/// reader then reports what is wrong with it).
ModelFileKind DetectModelFileKind(const std::string& yaml_text);

}  // namespace ferro::io
