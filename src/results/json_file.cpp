#include "results/json_file.h"

#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "common/error.h"

namespace ferro::results {

void WriteJsonFile(const std::string& path, const nlohmann::json& j) {
  std::ofstream out(path);
  FERRO_THROW_UNLESS(out.good(), fmt::format("cannot write '{}'", path));
  out << j.dump(2) << '\n';
  FERRO_THROW_UNLESS(out.good(), fmt::format("cannot write '{}'", path));
}

nlohmann::json ReadJsonFile(const std::string& path, const char* command) {
  std::ifstream in(path, std::ios::binary);
  if (!in.good()) throw InputError(fmt::format("{}: error: {}: the file cannot be read\n", path, command));
  std::stringstream text;
  text << in.rdbuf();
  try {
    return nlohmann::json::parse(text.str());
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(fmt::format("{}: error: {}: not valid JSON ({})\n", path, command, e.what()));
  }
}

const nlohmann::json& MemberOrNull(const nlohmann::json& j, const char* key) {
  static const nlohmann::json kNull;
  return j.is_object() && j.contains(key) ? j[key] : kNull;
}

}  // namespace ferro::results
