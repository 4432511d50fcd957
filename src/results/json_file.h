#pragma once
/// @file The JSON result files (summary.json, critical_speed.json, …): written whole at the end of
/// a stage, and read back by the commands that work on finished runs (report, test-zone).

#include <string>

#include <nlohmann/json.hpp>

namespace ferro::results {

/// Writes `j` to `path` with a two-space indent and a final newline.
/// @throws ferro::Error naming the file when it cannot be written.
void WriteJsonFile(const std::string& path, const nlohmann::json& j);

/// The parsed JSON file at `path`. `command` names the reader in the message.
/// @throws InputError "<path>: error: <command>: not valid JSON (…)" or "… cannot be read".
nlohmann::json ReadJsonFile(const std::string& path, const char* command);

/// j[key], or null when j is not an object or has no such key (const json's [] does not check).
const nlohmann::json& MemberOrNull(const nlohmann::json& j, const char* key);

}  // namespace ferro::results
