#include "cosim/child_process.h"

#include <fcntl.h>
#include <sched.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>
#include <thread>
#include <utility>

#include <fmt/format.h>

#include "common/error.h"

extern char** environ;

namespace ferro::cosim {

std::string ChildExit::Describe() const {
  if (exited) return fmt::format("exit code {}", code);
  if (signaled) return fmt::format("killed by signal {} ({})", signal, ::strsignal(signal));
  return "still running";
}

ChildProcess ChildProcess::Spawn(const std::string& program_as_given, const std::vector<std::string>& args,
                                 const ChildOptions& output) {
  // 1. argv: program, args..., nullptr (posix_spawn does not write through these pointers). A
  //    relative path is made absolute: the child may start in another folder.
  const bool search = program_as_given.find('/') == std::string::npos;
  const std::string program = search ? program_as_given : std::filesystem::absolute(program_as_given).string();
  std::vector<char*> argv;
  argv.reserve(args.size() + 2);
  argv.push_back(const_cast<char*>(program.c_str()));
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);

  // 2. Redirect stdout and stderr to the log file, if any.
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  struct ActionsGuard {
    posix_spawn_file_actions_t* a;
    ~ActionsGuard() { posix_spawn_file_actions_destroy(a); }
  } actions_guard{&actions};
  int log_fd = -1;
  if (!output.log_file.empty()) {
    log_fd = ::open(output.log_file.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
    if (log_fd < 0)
      throw Error(fmt::format("cannot start '{}': cannot open its log file '{}': {}", program_as_given, output.log_file,
                              std::strerror(errno)));
    posix_spawn_file_actions_adddup2(&actions, log_fd, STDOUT_FILENO);
    posix_spawn_file_actions_adddup2(&actions, log_fd, STDERR_FILENO);
  }

  if (!output.working_directory.empty())
    posix_spawn_file_actions_addchdir_np(&actions, output.working_directory.c_str());

  // 3. The environment: the parent's, with the entries given replacing those of the same name.
  std::vector<std::string> env_strings;
  for (char** e = environ; *e != nullptr; ++e) {
    const std::string entry(*e);
    const std::string name = entry.substr(0, entry.find('='));
    const bool replaced = std::any_of(output.environment.begin(), output.environment.end(),
                                      [&](const std::string& x) { return x.substr(0, x.find('=')) == name; });
    if (!replaced) env_strings.push_back(entry);
  }
  env_strings.insert(env_strings.end(), output.environment.begin(), output.environment.end());
  std::vector<char*> envp;
  envp.reserve(env_strings.size() + 1);
  for (std::string& e : env_strings) envp.push_back(e.data());
  envp.push_back(nullptr);

  // 4. Start it. glibc's posix_spawn reports exec failures (ENOENT, EACCES, a missing working
  //    directory) as its return value.
  pid_t pid = -1;
  const int rc = search ? ::posix_spawnp(&pid, program.c_str(), &actions, nullptr, argv.data(), envp.data())
                        : ::posix_spawn(&pid, program.c_str(), &actions, nullptr, argv.data(), envp.data());
  if (log_fd >= 0) ::close(log_fd);
  if (rc != 0)
    throw Error(fmt::format("cannot start '{}'{}: {}", program_as_given,
                            output.working_directory.empty() ? "" : " in '" + output.working_directory + "'",
                            std::strerror(rc)));
  ChildProcess child(pid, program_as_given);
  child.reaped_ = false;
  return child;
}

ChildProcess::ChildProcess(ChildProcess&& other) noexcept
    : pid_(other.pid_), reaped_(other.reaped_), program_(std::move(other.program_)), exit_(other.exit_) {
  other.reaped_ = true;
}

ChildProcess& ChildProcess::operator=(ChildProcess&& other) noexcept {
  if (this != &other) {
    Kill();
    pid_ = other.pid_;
    reaped_ = other.reaped_;
    program_ = std::move(other.program_);
    exit_ = other.exit_;
    other.reaped_ = true;
  }
  return *this;
}

ChildProcess::~ChildProcess() { Kill(); }

bool ChildProcess::Reap(int options) {
  if (reaped_) return true;
  int status = 0;
  pid_t r;
  do {
    r = ::waitpid(pid_, &status, options);
  } while (r < 0 && errno == EINTR);
  if (r == 0) return false;  // WNOHANG and still running
  reaped_ = true;
  if (r < 0) {
    // Somebody else reaped it (e.g. SIGCHLD ignored); its status is lost.
    exit_ = ChildExit{};
    return true;
  }
  exit_ = ChildExit{};
  if (WIFEXITED(status)) {
    exit_.exited = true;
    exit_.code = WEXITSTATUS(status);
  } else if (WIFSIGNALED(status)) {
    exit_.signaled = true;
    exit_.signal = WTERMSIG(status);
  }
  return true;
}

bool ChildProcess::Running() { return !Reap(WNOHANG); }

bool ChildProcess::WaitFor(double timeout_s, ChildExit* exit) {
  using Clock = std::chrono::steady_clock;
  const auto deadline = Clock::now() + std::chrono::duration<double>(std::max(0.0, timeout_s));
  auto pause = std::chrono::microseconds(100);
  // Polling with a growing pause: simple, no SIGCHLD handler to install in the host program.
  while (!Reap(WNOHANG)) {
    if (Clock::now() >= deadline) return false;
    std::this_thread::sleep_for(pause);
    pause = std::min(pause * 2, std::chrono::microseconds(10000));
  }
  if (exit != nullptr) *exit = exit_;
  return true;
}

ChildExit ChildProcess::WaitOrKill(double timeout_s) {
  ChildExit e;
  if (WaitFor(timeout_s, &e)) return e;
  Kill();
  throw Error(fmt::format("'{}' (pid {}) did not finish within {} s and was killed", program_, pid_, timeout_s));
}

ChildExit ChildProcess::Wait() {
  if (!reaped_) Reap(0);
  return exit_;
}

ChildExit ChildProcess::Kill(int signal) {
  if (!reaped_ && !Reap(WNOHANG)) {
    ::kill(pid_, signal);
    if (signal == SIGKILL) Reap(0);
  }
  return exit_;
}

void SetCpuAffinity(pid_t pid, int cpu) {
  const long online = ::sysconf(_SC_NPROCESSORS_ONLN);
  if (cpu < 0 || cpu >= online || cpu >= CPU_SETSIZE)
    throw Error(fmt::format("cpu affinity: expected a CPU in [0, {}), got {}", online, cpu));
  cpu_set_t set;
  CPU_ZERO(&set);
  CPU_SET(cpu, &set);
  if (::sched_setaffinity(pid, sizeof(set), &set) != 0)
    throw Error(fmt::format("cannot pin process {} to CPU {}: {}", pid, cpu, std::strerror(errno)));
}

int AvailableCpus() {
  cpu_set_t set;
  CPU_ZERO(&set);
  if (::sched_getaffinity(0, sizeof(set), &set) != 0) return 1;
  return std::max(1, CPU_COUNT(&set));
}

}  // namespace ferro::cosim
