#include "common/diagnostics.h"

#include <fmt/format.h>

#include "common/error.h"

namespace ferro {

std::string Diagnostic::Format() const {
  std::string prefix = where.file.empty() ? std::string("<input>") : where.file;
  if (where.line > 0) prefix += fmt::format(":{}", where.line);
  if (where.line > 0 && where.column > 0) prefix += fmt::format(":{}", where.column);
  const char* level = severity == Severity::kError ? "error" : "warning";
  if (key_path.empty()) return fmt::format("{}: {}: {}", prefix, level, message);
  return fmt::format("{}: {}: {}: {}", prefix, level, key_path, message);
}

void Diagnostics::Error(const SourceLocation& where, std::string key_path, std::string message) {
  items_.push_back({Diagnostic::Severity::kError, where, std::move(key_path), std::move(message)});
}

void Diagnostics::Warning(const SourceLocation& where, std::string key_path, std::string message) {
  items_.push_back({Diagnostic::Severity::kWarning, where, std::move(key_path), std::move(message)});
}

bool Diagnostics::has_errors() const { return error_count() > 0; }

std::vector<Diagnostic> Diagnostics::TakeUnreported() {
  std::vector<Diagnostic> fresh(items_.begin() + static_cast<std::ptrdiff_t>(reported_), items_.end());
  reported_ = items_.size();
  return fresh;
}

int Diagnostics::error_count() const {
  int n = 0;
  for (const auto& d : items_) n += d.severity == Diagnostic::Severity::kError ? 1 : 0;
  return n;
}

std::string Diagnostics::Format() const {
  std::string out;
  for (const auto& d : items_) {
    out += d.Format();
    out += '\n';
  }
  return out;
}

void Diagnostics::ThrowIfErrors() const {
  if (has_errors()) throw InputError(Format());
}

void SourceMap::Record(const std::string& key_path, const SourceLocation& where) {
  entries_.emplace_back(key_path, where);
}

SourceLocation SourceMap::Where(const std::string& key_path, const SourceLocation& fallback) const {
  std::string path = key_path;
  while (true) {
    for (const auto& [k, w] : entries_)
      if (k == path) return w;
    const std::size_t cut = path.find_last_of(".[");
    if (cut == std::string::npos) return fallback;
    path.resize(cut);
  }
}

}  // namespace ferro
