#include "io/model_file_reference.h"

#include "io/contact_case_file.h"
#include "io/mbs_model_file.h"
#include "io/run_file.h"
#include "schema/schema.h"
#include "schema/yaml_util.h"
#include "io/track_model_file.h"

namespace ferro::io {

std::vector<KeyReference> ModelFileKeyReferences() {
  std::vector<KeyReference> out;
  {
    RunFileSpec spec;
    const std::string base_dir = ".";
    out.push_back({"run-file", schema::DocumentSchema(
                                   "Run file keys", [&](schema::Archive* a) { DeclareRunFile(a, &spec, &base_dir); })});
  }
  {
    ContactCaseSpec spec;
    const std::string base_dir = ".";
    out.push_back({"contact-case-file", schema::DocumentSchema("Contact case file keys", [&](schema::Archive* a) {
                     DeclareContactCase(a, &spec, &base_dir);
                   })});
  }
  {
    multibody::ModelSpec spec;
    out.push_back({"mbs-model", schema::DocumentSchema("Multibody model file keys",
                                                       [&](schema::Archive* a) { DeclareMbsModel(a, &spec); })});
  }
  {
    TrackFileSpec spec;
    const std::string base_dir = ".";
    out.push_back({"track-model", schema::DocumentSchema("Track model file keys", [&](schema::Archive* a) {
                     DeclareTrackModel(a, &spec, &base_dir, nullptr);
                   })});
  }
  return out;
}

ModelFileKind DetectModelFileKind(const std::string& yaml_text) {
  Diagnostics ignored;  // a file that does not parse is reported by the reader it goes to
  schema::internal::YamlNode root;
  if (!schema::internal::ParseYaml(yaml_text, "", &ignored, &root) || !root.is_map()) return ModelFileKind::kTrack;
  if (root.FindKey("bodies") >= 0 || root.FindKey("subsystems") >= 0) return ModelFileKind::kMultibody;
  if (root.FindKey("wheelset") >= 0) return ModelFileKind::kContactCase;
  if (root.FindKey("vehicle") >= 0) return ModelFileKind::kRun;
  return ModelFileKind::kTrack;
}

}  // namespace ferro::io
