// Fuzz target: the multibody model file (io/mbs_model_file.h) read from memory: schema,
// subsystem files named relative to the example folder, model compilation and assembly.
#include "fuzz/fuzz_input.h"
#include "io/mbs_model_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text = ferro::fuzz::AsText(data, size);
  ferro::fuzz::ReadExpectingOnlyInputErrors([&](ferro::Diagnostics* diagnostics) {
    ferro::io::ParseMbsModel(text, "fuzz-mbs.yaml", ferro::fuzz::kBaseDir, {}, diagnostics);
  });
  return 0;
}
