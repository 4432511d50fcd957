#pragma once
/// @file A blocking request/response channel between two processes over a memory-mapped file
/// (paper §8: the vehicle and the track codes run as two programs that exchange
/// rail kinematics and contact forces through a mapped file).
///
/// The file holds a fixed header (magic, version, capacities, sequence numbers, the tag and the
/// payload sizes of the message in flight, each side's pid and state) followed by one request
/// buffer and one response buffer of doubles. The synchronisation lives in the mapped memory
/// (Boost.Interprocess process-shared mutex and conditions, plus lock-free std::atomic sequence
/// counters). Layout and protocol: docs/cosim.md, "Memory-mapped exchange".
///
/// The transport copies doubles and nothing else: a value sent is received bitwise identical.
/// No heap allocation happens in Call, Receive or Reply.

#include <cstdint>
#include <string>

#include <boost/interprocess/mapped_region.hpp>

namespace ferro::cosim {

/// How a side waits for the other side's message.
enum class ChannelSync {
  /// Spin on the sequence counter for up to `spin_time`, then block on a process-shared
  /// condition. The sender only takes the mutex when the receiver is actually blocked. The spin
  /// window adapts: it halves after each wait that had to block and doubles after each wait that
  /// ended while spinning, so a loaded machine degrades to kBlock; every 128th blocked wait
  /// retries the full window (the default).
  kSpinThenBlock,
  /// Always lock the process-shared mutex and block on the condition (no spinning at all).
  kBlock,
};

/// Tuning of a channel end; each process chooses its own.
struct MappedChannelOptions {
  ChannelSync sync{ChannelSync::kSpinThenBlock};
  /// Longest wait for the peer in any one Call/Receive (and for the file in Open), s, > 0.
  /// After it a ferro::Error is thrown; it bounds the time the peer may compute between messages.
  double timeout{60.0};
  /// Spin window before blocking (kSpinThenBlock), s, in [0, 1e-2].
  double spin_time{50e-6};
  /// While blocked, the waiter wakes up this often to check that the peer process is still
  /// alive and has not closed the channel, s, in (0, timeout].
  double liveness_period{20e-3};
};

/// One end of a memory-mapped request/response channel.
///
/// One side (the "caller", e.g. the track code) sends requests with Call() and blocks until the
/// response arrives; the other side (the "server", e.g. the vehicle code) loops on Receive() and
/// Reply(). Either the creator or the opener may be the caller. Messages are strictly
/// alternating: one request, then its response.
///
/// Failure modes, each a ferro::Error naming the file and what was being waited for, never a
/// hang: the peer process exits or is killed (detected within `liveness_period`), the peer closes
/// the channel while a response is awaited, the peer does not answer within `timeout`, a payload
/// larger than the declared capacity, a response size other than the one the caller expects, and a
/// file at `path` that is not a channel of this version (bad magic, version or size) or whose
/// creator is gone.
///
/// Not thread-safe: one thread per end.
class MappedChannel {
 public:
  /// Receive() returns this tag when the peer has called Close() (or destroyed its end).
  static constexpr int kPeerClosed = -1;

  /// Creates the channel file at `path` (replacing any file there), sized for requests of up to
  /// `max_request` doubles and responses of up to `max_response` doubles, and maps it. The file
  /// appears atomically (written under a temporary name, then renamed), so Open() never sees a
  /// half-initialised channel. The file is removed when this end is destroyed.
  /// @throws ferro::Error if max_request or max_response is < 0 or > 2^24, or the file cannot be
  ///         created or mapped (the message names the file and the OS error).
  static MappedChannel Create(const std::string& path, int max_request, int max_response,
                              const MappedChannelOptions& options = {});

  /// Opens the channel created by another process at `path`, waiting up to `timeout_s` (s, > 0)
  /// for the file to appear.
  /// @throws ferro::Error if no file appears within timeout_s; if the file is not a Ferro channel
  ///         (bad magic), has another layout version or a size inconsistent with its header; if
  ///         its creator has closed it or exited (a stale file from an earlier run); or if
  ///         another process has already opened it.
  static MappedChannel Open(const std::string& path, double timeout_s, const MappedChannelOptions& options = {});

  MappedChannel(MappedChannel&& other) noexcept;
  MappedChannel& operator=(MappedChannel&& other) noexcept;
  MappedChannel(const MappedChannel&) = delete;
  MappedChannel& operator=(const MappedChannel&) = delete;
  /// Closes this end (see Close()) and unmaps; the creator also removes the file.
  ~MappedChannel();

  /// Caller side: sends `request` (n_request doubles, tagged with `tag` ≥ 0) and blocks until
  /// the peer replies with exactly `n_response` doubles, written to `response`.
  /// @throws ferro::Error if tag < 0, n_request ∉ [0, max_request], n_response ∉ [0,
  ///         max_response], the channel is closed, the peer replies with another size, closes,
  ///         exits or does not answer within the timeout.
  void Call(int tag, const double* request, int n_request, double* response, int n_response);

  /// Server side: blocks until the next request arrives, copies it to `request` (capacity
  /// `max_request` doubles), stores its size in `*n_request` and returns its tag; returns
  /// kPeerClosed (and sets *n_request = 0) once the peer has closed the channel.
  /// @throws ferro::Error if the request holds more than max_request doubles, a previous request
  ///         has not been replied to, the peer exits or sends nothing within the timeout.
  int Receive(double* request, int max_request, int* n_request);

  /// Server side: answers the request last returned by Receive() with `n_response` doubles.
  /// @throws ferro::Error if there is no request to answer or n_response ∉ [0, max_response].
  void Reply(const double* response, int n_response);

  /// Tells the peer that this end is done (a waiting Receive() of the peer returns kPeerClosed;
  /// a waiting Call() of the peer throws). Idempotent; further calls on this end throw.
  void Close();

  /// Path of the channel file.
  const std::string& path() const { return path_; }
  /// Capacity of a request, in doubles.
  int max_request() const;
  /// Capacity of a response, in doubles.
  int max_response() const;
  /// Number of completed round trips seen by this end.
  std::uint64_t round_trips() const { return seq_; }

 private:
  MappedChannel(std::string path, boost::interprocess::mapped_region region, bool creator,
                const MappedChannelOptions& options);

  /* Waits until the counter selected by `which` reaches `target`; throws on failure. Returns
     false if the peer closed the channel instead. */
  bool WaitFor(int which, std::uint64_t target, const char* what);
  /* Publishes the counter selected by `which` as `value` and wakes the peer if it is blocked. */
  void Publish(int which, std::uint64_t value);
  void CheckPeer(const char* what, std::uint64_t target) const;
  void* base() const { return region_.get_address(); }

  std::string path_{};
  boost::interprocess::mapped_region region_{};
  bool creator_{false};
  bool closed_{false};
  bool pending_reply_{false};  // server: a request was received and not yet replied to
  std::uint64_t seq_{0};       // round trips completed by this end
  MappedChannelOptions options_{};
  double spin_budget_{0.0};         // adaptive spin window, s, in [min(1 µs, spin_time), spin_time]
  std::uint32_t blocked_waits_{0};  // consecutive waits that did not end while spinning
};

}  // namespace ferro::cosim
