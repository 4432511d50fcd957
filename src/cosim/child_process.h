#pragma once
/// @file A child program started with posix_spawn, owned RAII-style: used by
/// `ferro run --deployment mapped` to start the peer program (e.g. `ferro track-server ...`).

#include <signal.h>
#include <sys/types.h>

#include <string>
#include <utility>
#include <vector>

namespace ferro::cosim {

/// How a child program ended.
struct ChildExit {
  bool exited{false};    ///< True if it called exit(); `code` is then its exit code.
  int code{0};           ///< Exit code, 0–255 (when exited).
  bool signaled{false};  ///< True if a signal killed it; `signal` is then the signal number.
  int signal{0};
  /// "exit code N" or "killed by signal N (NAME)".
  std::string Describe() const;
  bool ok() const { return exited && code == 0; }
};

/// How the child is started: where its standard output and error go, the folder it runs in and
/// what it adds to the parent's environment.
struct ChildOptions {
  /// Empty: the child inherits the parent's stdout/stderr (passed through). Otherwise both are
  /// appended to this file, which is created if needed.
  std::string log_file{};
  /// Empty: the parent's working directory. Otherwise the child starts in this folder (a relative
  /// `program` or `log_file` is then still resolved from the parent's).
  std::string working_directory{};
  /// "NAME=value" entries set in the child's environment (over the parent's of the same name).
  std::vector<std::string> environment{};
};

/// A running child program. The destructor kills it (SIGKILL) and reaps it if it is still
/// running, so a parent that throws never leaves an orphan behind.
class ChildProcess {
 public:
  /// Starts `program` with arguments `args` (argv[1..]); `program` is searched in PATH when it
  /// holds no '/'. The child inherits the environment.
  /// @throws ferro::Error if the program cannot be started (not found, not executable) or the
  ///         log file cannot be opened; the message names the program and the OS error.
  static ChildProcess Spawn(const std::string& program, const std::vector<std::string>& args,
                            const ChildOptions& options = {});

  ChildProcess(ChildProcess&& other) noexcept;
  ChildProcess& operator=(ChildProcess&& other) noexcept;
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;
  ~ChildProcess();

  /// Process id (> 0 until the child has been reaped; then still the former id).
  pid_t pid() const { return pid_; }
  /// The program as given to Spawn, for messages.
  const std::string& program() const { return program_; }

  /// True while the child has not ended (reaps it if it has).
  bool Running();

  /// Waits up to `timeout_s` (s, ≥ 0) for the child to end. Returns true and stores how it ended
  /// in `*exit` if it did, false if it is still running.
  bool WaitFor(double timeout_s, ChildExit* exit);

  /// Waits for the child to end, at most `timeout_s` (s, ≥ 0); kills it if it has not ended by
  /// then and throws.
  /// @throws ferro::Error naming the program if it had to be killed.
  ChildExit WaitOrKill(double timeout_s);

  /// Waits, however long it takes, for the child to end (a plot script, a CalculiX job) and
  /// returns how it ended.
  ChildExit Wait();

  /// Sends `signal` (default SIGKILL) to the child if it is still running, then, for SIGKILL,
  /// reaps it. Returns how it ended (for another signal: the state so far).
  ChildExit Kill(int signal = SIGKILL);

  /// How the child ended; only meaningful once Running() is false.
  const ChildExit& exit_status() const { return exit_; }

 private:
  ChildProcess(pid_t pid, std::string program) : pid_(pid), program_(std::move(program)) {}
  bool Reap(int options);

  pid_t pid_{-1};
  bool reaped_{true};
  std::string program_{};
  ChildExit exit_{};
};

/// Restricts process `pid` (0: the calling process; a child's pid after Spawn) to CPU `cpu`.
/// The two programs of the mapped deployment should run on different cores: left to itself,
/// the scheduler tends to wake each on the other's core, and a spinning wait can then never see
/// the peer's answer (docs/performance.md, "Mapped exchange": 0.35 µs median round trip pinned,
/// 25 µs not pinned).
/// @throws ferro::Error if cpu is not in [0, number of online CPUs) or the call fails.
void SetCpuAffinity(pid_t pid, int cpu);

/// Number of CPUs this process may run on (≥ 1).
int AvailableCpus();

}  // namespace ferro::cosim
