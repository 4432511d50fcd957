// Fuzz target: the run file (io/run_file.h) read from memory and validated (not the files it
// names: those have their own targets).
#include "fuzz/fuzz_input.h"
#include "io/run_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text = ferro::fuzz::AsText(data, size);
  ferro::fuzz::ReadExpectingOnlyInputErrors([&](ferro::Diagnostics* diagnostics) {
    ferro::io::ParseRunFile(text, "fuzz-run.yaml", ferro::fuzz::kBaseDir, {}, diagnostics);
  });
  return 0;
}
