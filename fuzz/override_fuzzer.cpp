// Fuzz target: `--set key.path=value` overrides (schema/override.h) applied to a shipped model
// file of each kind, which is then read as usual.
//
// Input: byte 0 chooses the file (run, track, contact case, multibody); the rest holds one
// "key=value" argument per line, as the CLI's repeated --set options would give them.
#include <fstream>
#include <sstream>

#include "fuzz/fuzz_input.h"
#include "io/contact_case_file.h"
#include "io/mbs_model_file.h"
#include "schema/override.h"
#include "io/run_file.h"
#include "io/track_model_file.h"

namespace {

struct ShippedFile {
  std::string dir{};
  std::string text{};
};

ShippedFile Load(const std::string& example, const std::string& name) {
  ShippedFile f;
  f.dir = FERRO_SOURCE_DIR "/examples/" + example;
  std::ifstream in(f.dir + "/" + name, std::ios::binary);
  std::stringstream buffer;
  buffer << in.rdbuf();
  f.text = buffer.str();
  return f;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  static const ShippedFile kRun = Load("alfa-pendular", "run.yaml");
  static const ShippedFile kTrack = Load("track-validation", "track.yaml");
  static const ShippedFile kContact = Load("contact-manchester-a22", "case.yaml");
  static const ShippedFile kMbs = Load("mbs-pendulum", "pendulum.yaml");

  std::vector<std::string> arguments;
  std::istringstream lines(ferro::fuzz::AsText(data + 1, size - 1));
  for (std::string line; std::getline(lines, line);) arguments.push_back(line);

  ferro::fuzz::ReadExpectingOnlyInputErrors([&](ferro::Diagnostics* diagnostics) {
    const std::vector<ferro::schema::Override> overrides =
        ferro::schema::ParseOverrideArguments(arguments, diagnostics);
    switch (data[0] & 3) {
      case 0: ferro::io::ParseRunFile(kRun.text, "run.yaml", kRun.dir, overrides, diagnostics); break;
      case 1: ferro::io::ParseTrackModel(kTrack.text, "track.yaml", kTrack.dir, overrides, diagnostics); break;
      case 2: ferro::io::ParseContactCase(kContact.text, "case.yaml", kContact.dir, overrides, diagnostics); break;
      default: ferro::io::ParseMbsModel(kMbs.text, "pendulum.yaml", kMbs.dir, overrides, diagnostics); break;
    }
  });
  return 0;
}
