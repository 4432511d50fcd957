#include "results/result_files.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include <fmt/format.h>

#include "common/error.h"

namespace ferro::results {

std::FILE* OpenResultFile(const std::string& path, ResultFileMode mode) {
  if (mode == ResultFileMode::kAppend) {
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0)
      throw Error(fmt::format("cannot continue the result file '{}': it is missing", path));
  }
  std::FILE* f = std::fopen(path.c_str(), mode == ResultFileMode::kNew ? "w" : "a");
  if (f == nullptr) throw Error(fmt::format("cannot write the result file '{}': {}", path, std::strerror(errno)));
  return f;
}

long ResultFileSize(std::FILE* file) {
  std::fflush(file);
  struct stat st {};
  FERRO_THROW_UNLESS(::fstat(::fileno(file), &st) == 0, "ResultFileSize: fstat failed");
  return static_cast<long>(st.st_size);
}

void CutResultFile(std::FILE* file, long size, const std::string& path) {
  std::fflush(file);
  const long now = ResultFileSize(file);
  if (now < size)
    throw Error(
        fmt::format("cannot continue the result file '{}': it has {} bytes, the checkpoint wrote {}; "
                    "it is not the file the checkpoint was written with",
                    path, now, size));
  if (::ftruncate(::fileno(file), static_cast<off_t>(size)) != 0)
    throw Error(fmt::format("cannot cut the result file '{}' back to the checkpoint: {}", path, std::strerror(errno)));
  // "a" mode writes at the end, which is now `size`.
}

}  // namespace ferro::results
