#include "io/checkpoint_file.h"

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "common/error.h"

namespace ferro::io {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr const char* kFormat = "ferro-checkpoint";
constexpr int kFormatVersion = 1;

json::binary_t DoublesAsBytes(const std::vector<double>& v) {
  const auto* p = reinterpret_cast<const std::uint8_t*>(v.data());
  return json::binary_t(std::vector<std::uint8_t>(p, p + v.size() * sizeof(double)));
}

[[noreturn]] void Bad(const std::string& path, const std::string& what) {
  throw InputError(fmt::format("{}: error: {}; hint: run again without --resume to start from t = 0\n", path, what));
}

}  // namespace

void WriteCheckpointFile(const std::string& path, const StateArchive& archive) {
  json j;
  j["format"] = kFormat;
  j["version"] = kFormatVersion;
  j["texts"] = json::object();
  for (const auto& [k, v] : archive.texts()) j["texts"][k] = v;
  j["numbers"] = json::object();
  for (const auto& [k, v] : archive.numbers()) j["numbers"][k] = DoublesAsBytes(v);
  j["bytes"] = json::object();
  for (const auto& [k, v] : archive.bytes()) j["bytes"][k] = json::binary_t(v);
  const std::vector<std::uint8_t> cbor = json::to_cbor(j);
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(cbor.data()), static_cast<std::streamsize>(cbor.size()));
    out.close();
    if (!out) throw Error(fmt::format("cannot write the checkpoint '{}'", tmp));
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) throw Error(fmt::format("cannot write the checkpoint '{}': {}", path, ec.message()));
}

StateArchive ReadCheckpointFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    Bad(path,
        "no checkpoint to continue from (the run stopped before its first checkpoint, "
        "or run.checkpoint_every is 0)");
  const std::vector<std::uint8_t> cbor((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  json j;
  try {
    j = json::from_cbor(cbor);
  } catch (const json::exception& e) {
    Bad(path, fmt::format("not a readable checkpoint ({})", e.what()));
  }
  if (!j.is_object() || j.value("format", "") != kFormat)
    Bad(path, fmt::format("expected a ferro checkpoint (format '{}'), found another file", kFormat));
  if (j.value("version", 0) != kFormatVersion)
    Bad(path, fmt::format("expected checkpoint format version {}, found {}", kFormatVersion, j.value("version", 0)));
  StateArchive a;
  try {
    for (const auto& [k, v] : j.at("texts").items()) (*a.mutable_texts())[k] = v.get<std::string>();
    for (const auto& [k, v] : j.at("numbers").items()) {
      const std::vector<std::uint8_t>& b = v.get_binary();
      if (b.size() % sizeof(double) != 0) Bad(path, fmt::format("damaged value '{}'", k));
      std::vector<double>& d = (*a.mutable_numbers())[k];
      d.resize(b.size() / sizeof(double));
      if (!b.empty()) std::memcpy(d.data(), b.data(), b.size());
    }
    for (const auto& [k, v] : j.at("bytes").items()) (*a.mutable_bytes())[k] = v.get_binary();
  } catch (const json::exception& e) {
    Bad(path, fmt::format("damaged checkpoint ({})", e.what()));
  }
  return a;
}

}  // namespace ferro::io
