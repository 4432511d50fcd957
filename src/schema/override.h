#pragma once
/// @file `--set key.path=value`: a change of one value of a model file, applied to the parsed
/// tree before it is read, so that the value is checked like any other and reported as coming
/// from "<--set>".

#include <string>
#include <vector>

#include "common/diagnostics.h"

namespace ferro::schema {

/// One override: `key_path` as in the file ("run.speed_kmh", "static_loads[0].s"), `value` read
/// as YAML.
struct Override {
  std::string key_path{};
  std::string value{};
};

/// Splits a command-line argument "key=value" at its first '='.
/// @returns false (after reporting to `diagnostics`, file "<--set>") if there is no '=' or the
/// key is empty.
bool ParseOverrideArgument(const std::string& argument, Override* out, Diagnostics* diagnostics);

/// ParseOverrideArgument on each "key=value" argument (the CLI's --set options, the Python
/// module's overrides); a malformed one is reported to `diagnostics` and left out.
std::vector<Override> ParseOverrideArguments(const std::vector<std::string>& arguments, Diagnostics* diagnostics);

}  // namespace ferro::schema
