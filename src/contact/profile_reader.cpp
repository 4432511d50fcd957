#include "contact/profile_reader.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include <fmt/format.h>

#include "common/text.h"

namespace ferro::contact {
namespace {

std::string Trim(const std::string& s) {
  size_t b = 0, e = s.size();
  while (b < e && std::isspace(static_cast<unsigned char>(s[b]))) ++b;
  while (e > b && std::isspace(static_cast<unsigned char>(s[e - 1]))) --e;
  return s.substr(b, e - b);
}

std::string Lower(std::string s) {
  for (auto& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

/* Splits on blanks and, if `commas`, on commas. */
std::vector<std::string> Fields(const std::string& line, bool commas) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : line) {
    if (std::isspace(static_cast<unsigned char>(c)) || (commas && c == ',') || c == ';') {
      if (!cur.empty()) out.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  if (!cur.empty()) out.push_back(cur);
  return out;
}

bool ToDouble(const std::string& text, double* out) {
  if (text.empty()) return false;
  char* end = nullptr;
  *out = std::strtod(text.c_str(), &end);
  return end != text.c_str() && *end == '\0' && std::isfinite(*out);
}

ProfileFormat FormatFromExtension(const std::string& file) {
  const auto dot = file.find_last_of('.');
  const std::string ext = dot == std::string::npos ? "" : Lower(file.substr(dot + 1));
  if (ext == "prw" || ext == "prr") return ProfileFormat::kSimpack;
  if (ext == "dat") return ProfileFormat::kEn15302;
  return ProfileFormat::kCsv;
}

/* Plain columns of numbers (csv or en15302). */
bool ParseColumns(const std::string& text, const std::string& file, bool csv, double default_unit, ProfilePoints* out,
                  Diagnostics* diagnostics) {
  std::istringstream in(text);
  std::string line;
  int line_no = 0;
  double unit = default_unit;
  bool header_seen = false, data_seen = false;
  const int errors_before = diagnostics->error_count();
  while (std::getline(in, line)) {
    ++line_no;
    const std::string t = Trim(line);
    if (t.empty() || t[0] == '#' || t[0] == '!' || t[0] == '%') continue;
    const auto f = Fields(t, csv);
    double y = 0.0, z = 0.0;
    if (f.size() < 2 || !ToDouble(f[0], &y) || !ToDouble(f[1], &z)) {
      if (csv && !header_seen && !data_seen) {
        // Header: column names; units from the suffix.
        header_seen = true;
        const std::string h = Lower(f.empty() ? "" : f[0]);
        if (h == "y_mm" || h == "y[mm]" || h == "y(mm)") {
          unit = 1e-3;
        } else if (h == "y_m" || h == "y" || h == "y[m]") {
          unit = h == "y" ? default_unit : 1.0;
        } else {
          diagnostics->Error({file, line_no, 1}, "profile",
                             fmt::format("unknown header '{}'; expected the columns y_mm,z_mm (or y_m,z_m, or y,z "
                                         "in the case file's `units`)",
                                         t));
          return false;
        }
        continue;
      }
      diagnostics->Error({file, line_no, 1}, "profile",
                         fmt::format("expected two numbers y z, got '{}'", t.substr(0, 60)));
      if (diagnostics->error_count() - errors_before >= 20) return false;
      continue;
    }
    data_seen = true;
    out->y.push_back(y * unit);
    out->z.push_back(z * unit);
    out->line.push_back(line_no);
  }
  return diagnostics->error_count() == errors_before;
}

/* SIMPACK .prw/.prr. */
bool ParseSimpack(const std::string& text, const std::string& file, ProfilePoints* out, Diagnostics* diagnostics) {
  std::istringstream in(text);
  std::string line;
  int line_no = 0;
  std::map<std::string, double> keys;
  std::map<std::string, int> key_line;
  bool in_points = false, saw_points = false;
  std::vector<double> y, z;
  std::vector<int> lines;
  const int errors_before = diagnostics->error_count();
  while (std::getline(in, line)) {
    ++line_no;
    std::string t = Trim(line);
    if (t.empty() || t[0] == '!') continue;
    const auto bang = t.find('!');
    if (bang != std::string::npos) t = Trim(t.substr(0, bang));
    if (t == "point.begin") {
      in_points = true;
      saw_points = true;
      continue;
    }
    if (t == "point.end") {
      in_points = false;
      continue;
    }
    if (in_points) {
      const auto f = Fields(t, true);
      double a = 0.0, b = 0.0;
      if (f.size() < 2 || !ToDouble(f[0], &a) || !ToDouble(f[1], &b)) {
        diagnostics->Error({file, line_no, 1}, "profile",
                           fmt::format("expected 'y z [weight]', got '{}'", t.substr(0, 60)));
        continue;
      }
      y.push_back(a);
      z.push_back(b);
      lines.push_back(line_no);
      continue;
    }
    const auto eq = t.find('=');
    if (eq == std::string::npos) continue;
    const std::string key = Trim(t.substr(0, eq));
    std::string value = Trim(t.substr(eq + 1));
    double v = 0.0;
    if (ToDouble(value, &v) && !keys.count(key)) {  // the first occurrence (header.type, not spline.type)
      keys[key] = v;
      key_line[key] = line_no;
    }
  }
  if (!saw_points) {
    diagnostics->Error({file, 0, 0}, "profile", "no point.begin … point.end block; expected a SIMPACK .prw/.prr file");
    return false;
  }
  if (diagnostics->error_count() > errors_before) return false;
  const auto get = [&](const std::string& k, double def) { return keys.count(k) ? keys[k] : def; };
  const double type = get("type", -1);
  if (type == 0 && out->kind == ProfileKind::kWheel)
    diagnostics->Warning({file, key_line["type"], 1}, "profile",
                         "the file says type = 0 (rail) but is read as a wheel");
  if (type == 1 && out->kind == ProfileKind::kRail)
    diagnostics->Warning({file, key_line["type"], 1}, "profile",
                         "the file says type = 1 (wheel) but is read as a rail");
  if (get("rotate", 0.0) != 0.0) {
    diagnostics->Error({file, key_line["rotate"], 1}, "profile",
                       "rotate is not supported; expected 0; hint: rotate the points before exporting, or give the "
                       "rail inclination in the case file");
    return false;
  }
  const double f_len = get("units.len.f", 1000.0);  // file units per metre
  if (!(f_len > 0.0)) {
    diagnostics->Error({file, key_line["units.len.f"], 1}, "profile", "units.len.f: expected a number > 0");
    return false;
  }
  const double shift_y = get("shift.y", 0.0), shift_z = get("shift.z", 0.0);
  const double ymin = get("bound.y.min", 1.0), ymax = get("bound.y.max", 0.0);
  const double zmin = get("bound.z.min", 1.0), zmax = get("bound.z.max", 0.0);
  const bool mirror_y = get("mirror.y", 0.0) != 0.0, mirror_z = get("mirror.z", 0.0) != 0.0;
  const bool inversion = get("inversion", 0.0) != 0.0;
  std::vector<size_t> order;
  for (size_t i = 0; i < y.size(); ++i) {
    y[i] += shift_y;
    z[i] += shift_z;
    if (ymin <= ymax && (y[i] < ymin || y[i] > ymax)) continue;  // bounds active only if min <= max
    if (zmin <= zmax && (z[i] < zmin || z[i] > zmax)) continue;
    if (mirror_y) y[i] = -y[i];
    if (mirror_z) z[i] = -z[i];
    order.push_back(i);
  }
  if (inversion) std::reverse(order.begin(), order.end());
  for (size_t i : order) {
    out->y.push_back(y[i] / f_len);
    out->z.push_back(-z[i] / f_len);  // SIMPACK profile z points down
    out->line.push_back(lines[i]);
  }
  return true;
}

}  // namespace

std::string ToString(ProfileFormat format) {
  switch (format) {
    case ProfileFormat::kCsv: return "csv";
    case ProfileFormat::kEn15302: return "en15302";
    case ProfileFormat::kSimpack: return "simpack";
    default: return "auto";
  }
}

std::optional<ProfilePoints> ParseProfileText(const std::string& file_text, const std::string& file,
                                              const ProfileReadOptions& options, Diagnostics* diagnostics) {
  const std::string text(WithoutByteOrderMark(file_text));
  ProfilePoints p;
  p.kind = options.kind;
  p.source = file;
  const ProfileFormat format = options.format == ProfileFormat::kAuto ? FormatFromExtension(file) : options.format;
  bool ok = false;
  switch (format) {
    case ProfileFormat::kSimpack: ok = ParseSimpack(text, file, &p, diagnostics); break;
    case ProfileFormat::kEn15302: ok = ParseColumns(text, file, false, 1e-3, &p, diagnostics); break;
    default: ok = ParseColumns(text, file, true, options.csv_unit, &p, diagnostics); break;
  }
  if (!ok) return std::nullopt;
  if (options.mirror_y)
    for (double& v : p.y) v = -v;
  // Consecutive duplicates (exporters repeat end points) are dropped with a warning.
  {
    ProfilePoints kept = p;
    kept.y.clear();
    kept.z.clear();
    kept.line.clear();
    for (size_t i = 0; i < p.y.size(); ++i) {
      if (!kept.y.empty() && std::hypot(p.y[i] - kept.y.back(), p.z[i] - kept.z.back()) < kDuplicatePointDistance) {
        diagnostics->Warning({file, p.line[i], 1}, "profile",
                             fmt::format("point {} duplicates the point before it (within {:.3g} mm); dropped", i + 1,
                                         kDuplicatePointDistance * 1e3));
        continue;
      }
      kept.y.push_back(p.y[i]);
      kept.z.push_back(p.z[i]);
      kept.line.push_back(p.line[i]);
    }
    p = kept;
  }
  // Field side first: reverse (the order is a convention of the writer, not data).
  if (p.y.size() >= 2 && p.y.back() < p.y.front()) {
    std::reverse(p.y.begin(), p.y.end());
    std::reverse(p.z.begin(), p.z.end());
    std::reverse(p.line.begin(), p.line.end());
  }
  return p;
}

std::optional<ProfilePoints> ReadProfileFile(const std::string& path, const ProfileReadOptions& options,
                                             Diagnostics* diagnostics) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    diagnostics->Error(options.referenced_from, "profile",
                       fmt::format("cannot read the profile file '{}'; expected an existing, readable file", path));
    return std::nullopt;
  }
  std::stringstream buffer;
  buffer << in.rdbuf();
  auto points = ParseProfileText(buffer.str(), path, options, diagnostics);
  if (!points) return std::nullopt;
  if (!ValidateProfilePoints(*points, diagnostics)) return std::nullopt;
  return points;
}

std::string FormatProfileCsv(const ProfilePoints& points, const std::string& comment) {
  std::string out;
  std::istringstream c(comment);
  std::string line;
  while (std::getline(c, line)) out += "# " + line + "\n";
  out += "y_mm,z_mm\n";
  for (size_t i = 0; i < points.y.size(); ++i)
    out += fmt::format("{:.6f},{:.6f}\n", points.y[i] * 1e3, points.z[i] * 1e3);
  return out;
}

}  // namespace ferro::contact
