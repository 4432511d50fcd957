#pragma once
/// @file The CSV files a run writes as it goes (one flushed line per output), opened either new
/// (header to follow) or, for a run continued from a checkpoint, for appending after the line of
/// the checkpoint: the lines an interrupted run wrote past it are cut off first (docs/cosim.md §5).

#include <cstdio>
#include <string>

namespace ferro::results {

enum class ResultFileMode {
  kNew,     ///< created empty (an earlier file of that name is replaced)
  kAppend,  ///< an existing file, written at its end (CutResultFile first)
};

/// @throws ferro::Error naming the file when it cannot be opened (kAppend: when it is missing).
std::FILE* OpenResultFile(const std::string& path, ResultFileMode mode);

/// The file's size in bytes with everything written so far flushed: where a continuation
/// resumes writing.
long ResultFileSize(std::FILE* file);

/// Cuts the file to `size` bytes (from ResultFileSize at the checkpoint); later writes append
/// there. @throws ferro::Error naming `path` when the file is shorter (not the checkpoint's file)
/// or cannot be cut.
void CutResultFile(std::FILE* file, long size, const std::string& path);

}  // namespace ferro::results
