#pragma once
/// @file What every fuzz target shares: the input as text, the one outcome a reader may end with
/// besides success, and a per-process scratch file for the readers that take a path.
///
/// A reader given bad input reports it to its Diagnostics and returns, or throws InputError (the
/// CLI's exit code 2). Both are fine here. Anything else escapes LLVMFuzzerTestOneInput and is a
/// finding: another exception (std::terminate), FERRO_DEMAND's abort, a sanitizer report, a
/// timeout (-timeout) or an allocation beyond -rss_limit_mb / -malloc_limit_mb.

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <fstream>
#include <string>

#include "common/diagnostics.h"
#include "common/error.h"

namespace ferro::fuzz {

/// The fuzzer's bytes as a string (embedded NULs kept).
inline std::string AsText(const uint8_t* data, size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

/// Runs `read(&diagnostics)`; an InputError is the clean rejection and is swallowed, every
/// other exception propagates to libFuzzer as a crash.
template <typename Read>
void ReadExpectingOnlyInputErrors(Read&& read) {
  Diagnostics diagnostics;
  try {
    read(&diagnostics);
  } catch (const InputError&) {
  }
}

/// A file in /tmp private to this process, rewritten with `text` on every call (for readers that
/// only take a path). Its name ends with `extension` (".csv"), which some readers look at.
inline std::string WriteScratchFile(const std::string& text, const std::string& extension) {
  const std::string path = "/tmp/ferro-fuzz-" + std::to_string(::getpid()) + extension;
  std::ofstream(path, std::ios::binary | std::ios::trunc) << text;
  return path;
}

/// The folder the YAML targets resolve relative file names against: an example whose files
/// name ../../data/profiles/… and sibling model files, so that the seeds read as shipped.
inline const std::string kBaseDir = FERRO_SOURCE_DIR "/examples/alfa-pendular";

}  // namespace ferro::fuzz
