#include "common/state_archive.h"

#include <fmt/format.h>

#include "common/error.h"

namespace ferro {

namespace {

[[noreturn]] void Missing(const std::string& key) {
  throw Error(fmt::format("checkpoint: no value '{}'; the checkpoint is of another kind of run", key));
}

}  // namespace

void StateArchive::PutDoubles(const std::string& key, const double* values, size_t count) {
  numbers_[key].assign(values, values + count);
}

void StateArchive::PutMatrixRows(const std::string& key, const MatX& m, Eigen::Index rows) {
  FERRO_THROW_UNLESS(rows >= 0 && rows <= m.rows(), "PutMatrixRows: more rows than the matrix has");
  std::vector<double>& v = numbers_[key];
  v.resize(2 + static_cast<size_t>(rows * m.cols()));
  v[0] = static_cast<double>(rows);
  v[1] = static_cast<double>(m.cols());
  for (Eigen::Index c = 0; c < m.cols(); ++c)
    for (Eigen::Index r = 0; r < rows; ++r) v[static_cast<size_t>(2 + c * rows + r)] = m(r, c);
}

bool StateArchive::Has(const std::string& key) const {
  return texts_.count(key) > 0 || numbers_.count(key) > 0 || bytes_.count(key) > 0;
}

const std::string& StateArchive::Text(const std::string& key) const {
  const auto it = texts_.find(key);
  if (it == texts_.end()) Missing(key);
  return it->second;
}

const std::vector<double>& StateArchive::Doubles(const std::string& key) const {
  const auto it = numbers_.find(key);
  if (it == numbers_.end()) Missing(key);
  return it->second;
}

double StateArchive::Number(const std::string& key) const {
  const std::vector<double>& v = Doubles(key);
  if (v.size() != 1) throw Error(fmt::format("checkpoint: '{}' holds {} values, expected one number", key, v.size()));
  return v[0];
}

void StateArchive::GetVector(const std::string& key, VecX* v) const {
  const std::vector<double>& d = Doubles(key);
  if (static_cast<Eigen::Index>(d.size()) != v->size())
    throw Error(
        fmt::format("checkpoint: '{}' holds {} values, expected {} (the model differs)", key, d.size(), v->size()));
  for (size_t i = 0; i < d.size(); ++i) (*v)[static_cast<Eigen::Index>(i)] = d[i];
}

Eigen::Index StateArchive::GetMatrixRows(const std::string& key, MatX* m) const {
  const std::vector<double>& v = Doubles(key);
  if (v.size() < 2) throw Error(fmt::format("checkpoint: '{}' is not a matrix", key));
  const auto rows = static_cast<Eigen::Index>(v[0]), cols = static_cast<Eigen::Index>(v[1]);
  if (cols != m->cols() || static_cast<Eigen::Index>(v.size()) != 2 + rows * cols)
    throw Error(fmt::format("checkpoint: '{}' is a {} x {} matrix, expected {} columns", key, rows, cols, m->cols()));
  if (m->rows() < rows) m->conservativeResize(rows, cols);
  for (Eigen::Index c = 0; c < cols; ++c)
    for (Eigen::Index r = 0; r < rows; ++r) (*m)(r, c) = v[static_cast<size_t>(2 + c * rows + r)];
  return rows;
}

const std::vector<std::uint8_t>& StateArchive::Bytes(const std::string& key, size_t size) const {
  const auto it = bytes_.find(key);
  if (it == bytes_.end()) Missing(key);
  if (it->second.size() != size)
    throw Error(fmt::format("checkpoint: '{}' holds {} bytes, expected {} (written by another build)", key,
                            it->second.size(), size));
  return it->second;
}

}  // namespace ferro
