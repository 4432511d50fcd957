#include "cosim/mapped_channel.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <new>
#include <thread>
#include <utility>

#include <boost/date_time/posix_time/posix_time_types.hpp>
#include <boost/interprocess/file_mapping.hpp>
#include <boost/interprocess/sync/interprocess_condition.hpp>
#include <boost/interprocess/sync/interprocess_mutex.hpp>
#include <boost/interprocess/sync/scoped_lock.hpp>
#include <csignal>
#include <fmt/format.h>

#include "common/error.h"

namespace ferro::cosim {
namespace {

namespace bip = boost::interprocess;
using Clock = std::chrono::steady_clock;

/* "FERROMAP" in ASCII, little-endian: identifies a Ferro channel file. */
constexpr std::uint64_t kMagic = 0x50414D4F52524546ULL;
/* Bumped whenever ChannelHeader or the buffer layout changes. */
constexpr std::uint32_t kVersion = 1;
constexpr int kMaxCapacity = 1 << 24;
constexpr std::size_t kCacheLine = 64;
/* Smallest adaptive spin window, s: about one cache-line round trip between two cores, so that
   a wait that blocked can detect, cheaply, that spinning pays off again. */
constexpr double kMinSpin = 1e-6;
/* Every this many consecutive waits that had to block, the full spin window is tried again. */
constexpr std::uint32_t kProbePeriod = 128;

enum EndState : std::uint32_t { kNotAttached = 0, kAttached = 1, kClosedState = 2 };
enum Counter : int { kRequest = 0, kResponse = 1 };

/* The head of the mapped file. Only trivially copyable fields and lock-free atomics, so that the
   two processes see the same object; the sequence counters sit on their own cache lines because
   they are polled while spinning. */
struct ChannelHeader {
  std::uint64_t magic{};
  std::uint32_t version{};
  std::uint32_t header_bytes{};  // offset of the request buffer
  std::uint64_t file_bytes{};    // total size of the file
  std::int32_t max_request{};    // capacity of the request buffer, doubles
  std::int32_t max_response{};   // capacity of the response buffer, doubles
  std::uint64_t response_offset{};
  std::int32_t creator_pid{};
  std::atomic<std::int32_t> opener_pid{0};
  std::atomic<std::uint32_t> creator_state{kNotAttached};
  std::atomic<std::uint32_t> opener_state{kNotAttached};
  // The message in flight; written before the matching counter is published (release) and read
  // after it is observed (acquire).
  std::int32_t tag{};
  std::int32_t n_request{};
  std::int32_t n_response_expected{};
  std::int32_t n_response{};
  alignas(kCacheLine) std::atomic<std::uint64_t> counter[2]{};  // requests, responses posted
  alignas(kCacheLine) std::atomic<std::uint32_t> waiters[2]{};  // ends blocked on counter[i]
  bip::interprocess_mutex mutex;
  bip::interprocess_condition posted[2];  // counter[i] advanced
};
static_assert(std::atomic<std::uint64_t>::is_always_lock_free && std::atomic<std::uint32_t>::is_always_lock_free &&
                  std::atomic<std::int32_t>::is_always_lock_free,
              "the channel needs address-free atomics to share them between processes");

constexpr std::size_t RoundUp(std::size_t n) { return (n + kCacheLine - 1) / kCacheLine * kCacheLine; }

struct Layout {
  std::size_t header_bytes{};
  std::size_t response_offset{};
  std::size_t file_bytes{};
};

Layout ComputeLayout(int max_request, int max_response) {
  Layout l;
  l.header_bytes = RoundUp(sizeof(ChannelHeader));
  l.response_offset = l.header_bytes + RoundUp(sizeof(double) * static_cast<std::size_t>(max_request));
  l.file_bytes = l.response_offset + RoundUp(sizeof(double) * static_cast<std::size_t>(max_response));
  return l;
}

/* True unless the process is gone or a zombie (dead but not yet reaped by its parent: kill(pid, 0)
   still succeeds then, so /proc tells the difference). */
bool ProcessAlive(int pid) {
  if (pid <= 0) return true;  // not known yet
  if (::kill(pid, 0) != 0 && errno == ESRCH) return false;
  char path[64];
  std::snprintf(path, sizeof(path), "/proc/%d/stat", pid);
  const int fd = ::open(path, O_RDONLY | O_CLOEXEC);
  if (fd < 0) return errno != ENOENT;
  char buf[512];
  const ssize_t n = ::read(fd, buf, sizeof(buf) - 1);
  ::close(fd);
  if (n <= 0) return true;
  buf[n] = '\0';
  const char* paren = std::strrchr(buf, ')');  // the command name may hold spaces or ')'
  if (paren == nullptr || paren[1] == '\0' || paren[2] == '\0') return true;
  return paren[2] != 'Z' && paren[2] != 'X';
}

inline void CpuRelax() {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_ia32_pause();
#endif
}

boost::posix_time::ptime AbsTimeIn(double seconds) {
  return boost::posix_time::microsec_clock::universal_time() +
         boost::posix_time::microseconds(static_cast<std::int64_t>(seconds * 1e6));
}

[[noreturn]] void Fail(const std::string& path, const std::string& what) {
  throw Error(fmt::format("mapped channel '{}': {}", path, what));
}

std::string Errno() { return std::strerror(errno); }

ChannelHeader* Header(void* base) { return static_cast<ChannelHeader*>(base); }

void ValidateOptions(const MappedChannelOptions& o, const std::string& path) {
  if (!(o.timeout > 0.0)) Fail(path, fmt::format("timeout: expected a number > 0 in s, got {}", o.timeout));
  if (!(o.spin_time >= 0.0 && o.spin_time <= 1e-2))
    Fail(path, fmt::format("spin_time: expected a number in [0, 0.01] s, got {}", o.spin_time));
  if (!(o.liveness_period > 0.0 && o.liveness_period <= o.timeout))
    Fail(path, fmt::format("liveness_period: expected a number in (0, timeout = {}] s, got {}", o.timeout,
                           o.liveness_period));
}

}  // namespace

MappedChannel::MappedChannel(std::string path, bip::mapped_region region, bool creator,
                             const MappedChannelOptions& options)
    : path_(std::move(path)),
      region_(std::move(region)),
      creator_(creator),
      options_(options),
      spin_budget_(options.spin_time) {
  // The first conversion to Boost's UTC time initialises glibc's time-zone state, which
  // allocates; do it here rather than inside the first blocking wait of the run.
  (void)AbsTimeIn(0.0);
}

MappedChannel::MappedChannel(MappedChannel&& other) noexcept
    : path_(std::move(other.path_)),
      region_(std::move(other.region_)),
      creator_(other.creator_),
      closed_(other.closed_),
      pending_reply_(other.pending_reply_),
      seq_(other.seq_),
      options_(other.options_),
      spin_budget_(other.spin_budget_),
      blocked_waits_(other.blocked_waits_) {
  other.closed_ = true;
}

MappedChannel& MappedChannel::operator=(MappedChannel&& other) noexcept {
  if (this != &other) {
    this->~MappedChannel();
    new (this) MappedChannel(std::move(other));
  }
  return *this;
}

MappedChannel::~MappedChannel() {
  if (base() == nullptr) return;
  try {
    Close();
  } catch (...) {
    // Closing only fails if the peer holds the mutex forever; the peer then sees our state.
  }
  if (creator_) ::unlink(path_.c_str());
}

MappedChannel MappedChannel::Create(const std::string& path, int max_request, int max_response,
                                    const MappedChannelOptions& options) {
  ValidateOptions(options, path);
  if (max_request < 0 || max_request > kMaxCapacity)
    Fail(path, fmt::format("max_request: expected a number of doubles in [0, {}], got {}", kMaxCapacity, max_request));
  if (max_response < 0 || max_response > kMaxCapacity)
    Fail(path,
         fmt::format("max_response: expected a number of doubles in [0, {}], got {}", kMaxCapacity, max_response));
  const Layout layout = ComputeLayout(max_request, max_response);

  // 1. Build the channel under a temporary name so that an opener never maps it half-written.
  const std::string tmp = fmt::format("{}.tmp.{}", path, ::getpid());
  const int fd = ::open(tmp.c_str(), O_RDWR | O_CREAT | O_TRUNC | O_CLOEXEC, 0600);
  if (fd < 0) Fail(path, fmt::format("cannot create '{}': {}", tmp, Errno()));
  if (::ftruncate(fd, static_cast<off_t>(layout.file_bytes)) != 0) {
    const std::string err = Errno();
    ::close(fd);
    ::unlink(tmp.c_str());
    Fail(path, fmt::format("cannot size '{}' to {} bytes: {}", tmp, layout.file_bytes, err));
  }
  ::close(fd);

  bip::mapped_region region;
  try {
    bip::file_mapping mapping(tmp.c_str(), bip::read_write);
    region = bip::mapped_region(mapping, bip::read_write);
  } catch (const bip::interprocess_exception& e) {
    ::unlink(tmp.c_str());
    Fail(path, fmt::format("cannot map '{}': {}", tmp, e.what()));
  }

  // 2. Touch every page now (no page fault, or SIGBUS on a full tmpfs, during the run) and
  //    construct the header in place; the mutex and conditions are process-shared.
  std::memset(region.get_address(), 0, layout.file_bytes);
  auto* h = new (region.get_address()) ChannelHeader();
  h->magic = kMagic;
  h->version = kVersion;
  h->header_bytes = static_cast<std::uint32_t>(layout.header_bytes);
  h->file_bytes = layout.file_bytes;
  h->max_request = max_request;
  h->max_response = max_response;
  h->response_offset = layout.response_offset;
  h->creator_pid = static_cast<std::int32_t>(::getpid());
  h->creator_state.store(kAttached, std::memory_order_seq_cst);

  // 3. Publish it under its real name (atomic on POSIX file systems).
  if (::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string err = Errno();
    ::unlink(tmp.c_str());
    Fail(path, fmt::format("cannot rename '{}' to it: {}", tmp, err));
  }
  return MappedChannel(path, std::move(region), true, options);
}

MappedChannel MappedChannel::Open(const std::string& path, double timeout_s, const MappedChannelOptions& options) {
  ValidateOptions(options, path);
  if (!(timeout_s > 0.0)) Fail(path, fmt::format("open timeout: expected a number > 0 in s, got {}", timeout_s));

  // 1. Wait for the file (the creator may still be starting up).
  const auto deadline = Clock::now() + std::chrono::duration<double>(timeout_s);
  auto pause = std::chrono::microseconds(200);
  struct stat st {};
  while (::stat(path.c_str(), &st) != 0) {
    if (errno != ENOENT) Fail(path, fmt::format("cannot stat the file: {}", Errno()));
    if (Clock::now() >= deadline)
      Fail(path, fmt::format("no channel file appeared within {} s; is the peer program running "
                             "and writing to this path?",
                             timeout_s));
    std::this_thread::sleep_for(pause);
    pause = std::min(pause * 2, std::chrono::microseconds(20000));
  }

  // 2. Map it and check that it is a channel of this version, with a consistent size.
  const auto size = static_cast<std::size_t>(st.st_size);
  if (size < sizeof(ChannelHeader))
    Fail(path, fmt::format("not a Ferro channel file: {} bytes, smaller than the {}-byte header", size,
                           sizeof(ChannelHeader)));
  bip::mapped_region region;
  try {
    bip::file_mapping mapping(path.c_str(), bip::read_write);
    region = bip::mapped_region(mapping, bip::read_write);
  } catch (const bip::interprocess_exception& e) {
    Fail(path, fmt::format("cannot map the file: {}", e.what()));
  }
  auto* h = Header(region.get_address());
  if (h->magic != kMagic)
    Fail(path, fmt::format("not a Ferro channel file (magic 0x{:016x}, expected 0x{:016x}); "
                           "hint: remove it or choose another path",
                           h->magic, kMagic));
  if (h->version != kVersion)
    Fail(path, fmt::format("channel layout version {}, expected {}; hint: both programs must be "
                           "the same Ferro build",
                           h->version, kVersion));
  const Layout layout = ComputeLayout(h->max_request, h->max_response);
  if (h->max_request < 0 || h->max_response < 0 || h->file_bytes != layout.file_bytes ||
      h->header_bytes != layout.header_bytes || h->response_offset != layout.response_offset ||
      region.get_size() < layout.file_bytes)
    Fail(path, fmt::format("corrupt channel header: capacities {} and {} doubles need {} bytes, "
                           "the header says {} and the file has {}",
                           h->max_request, h->max_response, layout.file_bytes, h->file_bytes, region.get_size()));

  // 3. Refuse a stale file (creator gone) and a channel somebody else already uses.
  if (h->creator_state.load() == kClosedState)
    Fail(path, fmt::format("stale channel: closed by its creator (pid {}); hint: remove it", h->creator_pid));
  if (!ProcessAlive(h->creator_pid))
    Fail(path, fmt::format("stale channel: its creator (pid {}) has exited; hint: remove it", h->creator_pid));
  std::int32_t expected = 0;
  const auto me = static_cast<std::int32_t>(::getpid());
  if (!h->opener_pid.compare_exchange_strong(expected, me))
    Fail(path, fmt::format("already opened by process {}", expected));
  h->opener_state.store(kAttached);
  return MappedChannel(path, std::move(region), false, options);
}

int MappedChannel::max_request() const { return base() ? Header(base())->max_request : 0; }
int MappedChannel::max_response() const { return base() ? Header(base())->max_response : 0; }

void MappedChannel::CheckPeer(const char* what, std::uint64_t target) const {
  const ChannelHeader* h = Header(base());
  const int peer = creator_ ? h->opener_pid.load() : h->creator_pid;
  if (!ProcessAlive(peer))
    Fail(path_, fmt::format("the peer process (pid {}) exited while this end (pid {}) was waiting "
                            "for {} #{}",
                            peer, ::getpid(), what, target));
}

void MappedChannel::Publish(int which, std::uint64_t value) {
  ChannelHeader* h = Header(base());
  if (options_.sync == ChannelSync::kBlock) {
    bip::scoped_lock<bip::interprocess_mutex> lock(h->mutex, AbsTimeIn(options_.timeout));
    if (!lock.owns())
      Fail(path_, fmt::format("could not lock the channel within {} s to post message #{}; the "
                              "peer died holding it?",
                              options_.timeout, value));
    h->counter[which].store(value, std::memory_order_seq_cst);
    h->posted[which].notify_one();
    return;
  }
  // Dekker pairing with WaitFor(): we store the counter, then read `waiters`; the waiter
  // increments `waiters`, then reads the counter (both seq_cst), so at least one sees the other.
  h->counter[which].store(value, std::memory_order_seq_cst);
  if (h->waiters[which].load(std::memory_order_seq_cst) != 0) {
    bip::scoped_lock<bip::interprocess_mutex> lock(h->mutex, AbsTimeIn(options_.timeout));
    if (!lock.owns())
      Fail(path_, fmt::format("could not lock the channel within {} s to post message #{}; the "
                              "peer died holding it?",
                              options_.timeout, value));
    h->posted[which].notify_one();
  }
}

bool MappedChannel::WaitFor(int which, std::uint64_t target, const char* what) {
  ChannelHeader* h = Header(base());
  std::atomic<std::uint64_t>& counter = h->counter[which];
  const std::atomic<std::uint32_t>& peer_state = creator_ ? h->opener_state : h->creator_state;
  // Seeing the peer closed (seq_cst) implies seeing every message it posted before, so the
  // counter is read once more before reporting the closure.
  auto peer_closed = [&] {
    return peer_state.load(std::memory_order_seq_cst) == kClosedState &&
           counter.load(std::memory_order_acquire) < target;
  };
  if (counter.load(std::memory_order_acquire) >= target) return true;

  // 1. Spin: the peer usually answers within microseconds when it runs on the other core.
  //    The spin window adapts (like glibc's adaptive mutexes): it doubles, up to spin_time,
  //    after a wait that ended while spinning and halves after one that had to block. On a loaded
  //    machine, where the peer is not running while we spin (it may need our CPU), the window
  //    shrinks to kMinSpin and the channel behaves like kBlock; every kProbePeriod-th blocked
  //    wait retries the full window, so spinning resumes when the machine becomes quiet.
  const auto start = Clock::now();
  const bool spin = options_.sync == ChannelSync::kSpinThenBlock && options_.spin_time > 0.0;
  if (spin) {
    if (++blocked_waits_ % kProbePeriod == 0) spin_budget_ = options_.spin_time;
    const auto spin_end = start + std::chrono::duration<double>(spin_budget_);
    for (unsigned i = 1;; ++i) {
      if (counter.load(std::memory_order_acquire) >= target) {
        spin_budget_ = std::min(options_.spin_time, 2.0 * spin_budget_);
        blocked_waits_ = 0;
        return true;
      }
      CpuRelax();
      if ((i & 63U) == 0) {
        if (peer_closed()) return false;
        if (Clock::now() >= spin_end) break;
      }
    }
    spin_budget_ = std::max(std::min(kMinSpin, options_.spin_time), 0.5 * spin_budget_);
  }

  // 2. Block on the condition, waking every liveness_period to check the peer and the deadline.
  const auto deadline = start + std::chrono::duration<double>(options_.timeout);
  bip::scoped_lock<bip::interprocess_mutex> lock(h->mutex, AbsTimeIn(options_.timeout));
  if (!lock.owns())
    Fail(path_, fmt::format("could not lock the channel within {} s while waiting for {} #{}; "
                            "the peer died holding it?",
                            options_.timeout, what, target));
  struct WaiterGuard {
    std::atomic<std::uint32_t>& w;
    explicit WaiterGuard(std::atomic<std::uint32_t>& x) : w(x) { w.fetch_add(1, std::memory_order_seq_cst); }
    ~WaiterGuard() { w.fetch_sub(1, std::memory_order_seq_cst); }
  } guard(h->waiters[which]);
  for (;;) {
    if (counter.load(std::memory_order_seq_cst) >= target) return true;
    if (peer_closed()) return false;
    if (Clock::now() >= deadline)
      Fail(path_, fmt::format("no answer from the peer within {} s while waiting for {} #{}; "
                              "hint: the peer is stuck or much slower than expected, or raise "
                              "the timeout",
                              options_.timeout, what, target));
    // The peer's pid is only looked at after a quiet liveness period (it costs system calls).
    if (!h->posted[which].timed_wait(lock, AbsTimeIn(options_.liveness_period))) CheckPeer(what, target);
  }
}

void MappedChannel::Call(int tag, const double* request, int n_request, double* response, int n_response) {
  if (closed_ || base() == nullptr) Fail(path_, "Call on a closed channel");
  ChannelHeader* h = Header(base());
  if (tag < 0) Fail(path_, fmt::format("Call: tag must be >= 0, got {}", tag));
  if (n_request < 0 || n_request > h->max_request)
    Fail(path_, fmt::format("Call: request size expected in [0, {}] doubles (the declared "
                            "max_request), got {}",
                            h->max_request, n_request));
  if (n_response < 0 || n_response > h->max_response)
    Fail(path_, fmt::format("Call: response size expected in [0, {}] doubles (the declared "
                            "max_response), got {}",
                            h->max_response, n_response));
  if (pending_reply_) Fail(path_, "Call while a received request awaits its Reply");

  auto* buffer = reinterpret_cast<double*>(static_cast<char*>(base()) + h->header_bytes);
  if (n_request > 0) std::memcpy(buffer, request, sizeof(double) * static_cast<std::size_t>(n_request));
  h->tag = tag;
  h->n_request = n_request;
  h->n_response_expected = n_response;
  ++seq_;
  Publish(kRequest, seq_);
  if (!WaitFor(kResponse, seq_, "the response to request"))
    Fail(path_, fmt::format("the peer closed the channel before answering request #{} (tag {})", seq_, tag));
  if (h->n_response != n_response)
    Fail(path_, fmt::format("response to request #{} (tag {}): expected {} doubles, the peer "
                            "replied {}",
                            seq_, tag, n_response, h->n_response));
  const auto* reply = reinterpret_cast<const double*>(static_cast<const char*>(base()) + h->response_offset);
  if (n_response > 0) std::memcpy(response, reply, sizeof(double) * static_cast<std::size_t>(n_response));
}

int MappedChannel::Receive(double* request, int max_request, int* n_request) {
  if (closed_ || base() == nullptr) Fail(path_, "Receive on a closed channel");
  if (pending_reply_) Fail(path_, fmt::format("Receive before replying to request #{}", seq_ + 1));
  ChannelHeader* h = Header(base());
  if (!WaitFor(kRequest, seq_ + 1, "request")) {
    *n_request = 0;
    return kPeerClosed;
  }
  const int n = h->n_request;
  if (n < 0 || n > h->max_request || n > max_request)
    Fail(path_, fmt::format("Receive: request #{} (tag {}) holds {} doubles, more than the "
                            "receive buffer ({}) or the declared max_request ({})",
                            seq_ + 1, h->tag, n, max_request, h->max_request));
  const auto* buffer = reinterpret_cast<const double*>(static_cast<const char*>(base()) + h->header_bytes);
  if (n > 0) std::memcpy(request, buffer, sizeof(double) * static_cast<std::size_t>(n));
  *n_request = n;
  pending_reply_ = true;
  return h->tag;
}

void MappedChannel::Reply(const double* response, int n_response) {
  if (closed_ || base() == nullptr) Fail(path_, "Reply on a closed channel");
  if (!pending_reply_) Fail(path_, "Reply without a received request");
  ChannelHeader* h = Header(base());
  if (n_response < 0 || n_response > h->max_response)
    Fail(path_, fmt::format("Reply: response size expected in [0, {}] doubles (the declared "
                            "max_response), got {}",
                            h->max_response, n_response));
  auto* reply = reinterpret_cast<double*>(static_cast<char*>(base()) + h->response_offset);
  if (n_response > 0) std::memcpy(reply, response, sizeof(double) * static_cast<std::size_t>(n_response));
  h->n_response = n_response;
  const int expected = h->n_response_expected;
  pending_reply_ = false;
  ++seq_;
  // Publish even a wrong size, so that the caller fails at once with its own message.
  Publish(kResponse, seq_);
  if (n_response != expected)
    Fail(path_, fmt::format("Reply to request #{} (tag {}): the caller expects {} doubles, got {}", seq_, h->tag,
                            expected, n_response));
}

void MappedChannel::Close() {
  if (closed_ || base() == nullptr) return;
  closed_ = true;
  ChannelHeader* h = Header(base());
  (creator_ ? h->creator_state : h->opener_state).store(kClosedState, std::memory_order_seq_cst);
  // Wake a blocked peer; it also notices the state within its liveness period if this fails.
  bip::scoped_lock<bip::interprocess_mutex> lock(h->mutex, AbsTimeIn(0.1));
  if (lock.owns()) {
    h->posted[kRequest].notify_all();
    h->posted[kResponse].notify_all();
  }
}

}  // namespace ferro::cosim
