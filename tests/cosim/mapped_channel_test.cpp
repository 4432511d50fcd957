/// @file MappedChannel (two processes exchanging through a memory-mapped file) and ChildProcess.
///
/// What the tests guard against:
///  - any change of a value on the way (the transport must copy doubles bitwise: every payload
///    double is a random 64-bit pattern, NaN payloads, signed zeros and subnormals included, and
///    is compared by its bits, in both directions, over 2·10⁴ round trips per sync variant);
///  - a hang when the peer process dies, stops answering or closes (each must be a ferro::Error
///    that names the file and what was awaited);
///  - a foreign, stale, corrupt or busy file at the path, and payloads larger than declared;
///  - heap allocation in Call/Receive/Reply (malloc is interposed and counted, in both processes).
/// Checked to fail (each broken on purpose once, then restored): flipping the lowest bit of the
/// last response double in Reply() fails TwoProcessesExchange and EndToEndWithSpawnedProgram on
/// round trip 0; removing the liveness check (CheckPeer) from the blocking wait turns both
/// PeerKilledWhile* tests into "no answer from the peer within 30 s" failures after 30 s; one
/// std::string temporary in Call() fails the allocation count of TwoProcessesExchange.
/// No timing is asserted: latencies are in benchmarks/cosim_exchange_benchmark.cpp.

#include "cosim/mapped_channel.h"

#include <fcntl.h>
#include <sched.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <bit>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "common/error.h"
#include "cosim/child_process.h"

#include "../common/malloc_counter.h"

using ferro::test::g_allocations;

namespace ferro::cosim {
namespace {

// The production payloads (task H4): 8 wheels × 13 doubles of rail kinematics plus a 4-double
// header per request, 8 wheels × 8 doubles of contact forces per response.
constexpr int kMaxRequest = 8 * 13 + 4;
constexpr int kMaxResponse = 8 * 8;
constexpr int kRoundTrips = 20000;
constexpr std::uint64_t kSeed = 20261212;

std::string UniquePath(const std::string& name) {
  static int counter = 0;
  const char* dir = std::getenv("TMPDIR");
  std::string base = (dir != nullptr && *dir != '\0') ? dir : "/tmp";
  if (::access("/dev/shm", W_OK) == 0) base = "/dev/shm";
  return base + "/ferro_channel_test_" + std::to_string(::getpid()) + "_" + std::to_string(counter++) + "_" + name;
}

std::uint64_t Bits(double x) { return std::bit_cast<std::uint64_t>(x); }

/* Request k: its tag, size and values, the same sequence in both processes. The values are
   arbitrary 64-bit patterns (NaNs with payloads, infinities, -0, subnormals) so that any
   arithmetic or conversion on the way would show. */
struct RequestStream {
  std::mt19937_64 rng{kSeed};
  int Next(double* request, int* n_request) {
    const int tag = static_cast<int>(rng() % 4);
    *n_request = static_cast<int>(rng() % (kMaxRequest + 1));
    if (rng() % 8 == 0) *n_request = kMaxRequest;  // the full size often
    for (int i = 0; i < *n_request; ++i) request[i] = std::bit_cast<double>(rng());
    return tag;
  }
};

int ResponseSize(int tag) { return tag == 3 ? 0 : kMaxResponse; }  // tag 3: "step done"

/* The server's function: response bits are a fixed mix of the request bits and the tag, so the
   caller can predict them exactly. */
void Serve(int tag, const double* request, int n_request, double* response, int n_response) {
  for (int j = 0; j < n_response; ++j) {
    const std::uint64_t in = n_request > 0 ? Bits(request[j % n_request]) : 0;
    response[j] = std::bit_cast<double>(in ^ (0x9E3779B97F4A7C15ULL * static_cast<std::uint64_t>(j + 1)) ^
                                        static_cast<std::uint64_t>(tag));
  }
}

/* Runs `body` in a forked child process; the child exits with body's return value (or 100 on an
   exception, printed to stderr). */
template <class Body>
pid_t Fork(Body body) {
  std::fflush(nullptr);
  const pid_t pid = ::fork();
  if (pid == 0) {
    int rc = 100;
    try {
      rc = body();
    } catch (const std::exception& e) {
      std::fprintf(stderr, "child %d: %s\n", ::getpid(), e.what());
    }
    std::fflush(nullptr);
    ::_exit(rc);
  }
  return pid;
}

int WaitExitCode(pid_t pid) {
  int status = 0;
  if (::waitpid(pid, &status, 0) != pid) return -1;
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  return 1000 + WTERMSIG(status);
}

/* Expects `f` to throw ferro::Error whose message holds every one of `parts`. */
template <class F>
void ExpectError(F f, const std::vector<std::string>& parts) {
  try {
    f();
    ADD_FAILURE() << "no exception; expected one mentioning '" << parts.front() << "'";
  } catch (const Error& e) {
    const std::string what = e.what();
    for (const std::string& p : parts)
      EXPECT_NE(what.find(p), std::string::npos) << "message: " << what << "\nmissing: " << p;
  }
}

/* Server loop of the child: answers until the caller closes, checking that every request is the
   expected one bit for bit. Exit codes: 0 ok, 3 request mismatch, 4 allocations, 5 bad count. */
int ServerLoop(const std::string& path, const MappedChannelOptions& options) {
  MappedChannel ch = MappedChannel::Open(path, 10.0, options);
  RequestStream expected;
  std::vector<double> want(kMaxRequest), got(kMaxRequest), response(kMaxResponse);
  long allocations = 0;
  int count = 0;
  for (;;) {
    int n = -1;
    const long before = g_allocations.load();
    const int tag = ch.Receive(got.data(), kMaxRequest, &n);
    if (tag == MappedChannel::kPeerClosed) break;
    int n_want = 0;
    const int tag_want = expected.Next(want.data(), &n_want);
    if (tag != tag_want || n != n_want) return 3;
    for (int i = 0; i < n; ++i)
      if (Bits(got[static_cast<std::size_t>(i)]) != Bits(want[static_cast<std::size_t>(i)])) return 3;
    const int n_response = ResponseSize(tag);
    Serve(tag, got.data(), n, response.data(), n_response);
    ch.Reply(response.data(), n_response);
    allocations += g_allocations.load() - before;
    ++count;
  }
  if (allocations != 0) return 4;
  return count == kRoundTrips ? 0 : 5;
}

class TwoProcessesExchange : public ::testing::TestWithParam<ChannelSync> {};

// Every double of 2·10⁴ requests and responses arrives bitwise identical to the in-process
// result of the same function, with no heap allocation in either process, for both waits.
TEST_P(TwoProcessesExchange, PayloadsArriveBitwiseIdenticalWithoutAllocation) {
  MappedChannelOptions options;
  options.sync = GetParam();
  options.timeout = 30.0;
  const std::string path = UniquePath("exchange");
  MappedChannel ch = MappedChannel::Create(path, kMaxRequest, kMaxResponse, options);
  const pid_t child = Fork([&] { return ServerLoop(path, options); });
  ASSERT_GT(child, 0);

  RequestStream stream;
  std::vector<double> request(kMaxRequest), response(kMaxResponse), want(kMaxResponse);
  long mismatches = 0;
  long allocations = 0;
  for (int k = 0; k < kRoundTrips; ++k) {
    int n = 0;
    const int tag = stream.Next(request.data(), &n);
    const int n_response = ResponseSize(tag);
    const long before = g_allocations.load();
    ch.Call(tag, request.data(), n, response.data(), n_response);
    allocations += g_allocations.load() - before;
    Serve(tag, request.data(), n, want.data(), n_response);
    for (int j = 0; j < n_response; ++j)
      if (Bits(response[static_cast<std::size_t>(j)]) != Bits(want[static_cast<std::size_t>(j)])) ++mismatches;
    if (mismatches != 0) {
      ADD_FAILURE() << "round trip " << k << ": response differs from the in-process call";
      break;
    }
  }
  EXPECT_EQ(mismatches, 0);
  EXPECT_EQ(allocations, 0);
  EXPECT_EQ(ch.round_trips(), static_cast<std::uint64_t>(kRoundTrips));
  ch.Close();  // the child's Receive returns kPeerClosed
  EXPECT_EQ(WaitExitCode(child), 0) << "child: 3 request mismatch, 4 allocations, 5 bad count";
}

INSTANTIATE_TEST_SUITE_P(Sync, TwoProcessesExchange,
                         ::testing::Values(ChannelSync::kSpinThenBlock, ChannelSync::kBlock),
                         [](const auto& param_info) {
                           return param_info.param == ChannelSync::kBlock ? "Block" : "SpinThenBlock";
                         });

// The server dies (SIGKILL) after 1000 answers, with a request pending: the caller gets an error
// naming the file, the dead pid and what it waited for — long before its 30 s timeout.
TEST(MappedChannel, PeerKilledWhileCallerWaitsIsAnErrorNotAHang) {
  MappedChannelOptions options;
  options.timeout = 30.0;
  const std::string path = UniquePath("killed_server");
  MappedChannel ch = MappedChannel::Create(path, kMaxRequest, kMaxResponse, options);
  const pid_t child = Fork([&] {
    MappedChannel server = MappedChannel::Open(path, 10.0);
    std::vector<double> req(kMaxRequest), resp(kMaxResponse, 1.0);
    for (int k = 0;; ++k) {
      int n = 0;
      server.Receive(req.data(), kMaxRequest, &n);
      if (k == 1000) ::raise(SIGKILL);  // dies mid-run, without closing
      server.Reply(resp.data(), kMaxResponse);
    }
    return 0;
  });
  std::vector<double> req(kMaxRequest, 0.5), resp(kMaxResponse);
  for (int k = 0; k < 1000; ++k) ch.Call(0, req.data(), kMaxRequest, resp.data(), kMaxResponse);
  ExpectError(
      [&] { ch.Call(0, req.data(), kMaxRequest, resp.data(), kMaxResponse); },
      {path, "peer process (pid " + std::to_string(child) + ") exited", "waiting for the response to request #1001"});
  EXPECT_EQ(WaitExitCode(child), 1000 + SIGKILL);
}

// The caller dies while the server waits for the next request: the server gets an error, not a
// hang (the track-server must not outlive a crashed `ferro run`).
TEST(MappedChannel, PeerKilledWhileServerWaitsIsAnErrorNotAHang) {
  MappedChannelOptions options;
  options.timeout = 30.0;
  const std::string path = UniquePath("killed_caller");
  MappedChannel ch = MappedChannel::Create(path, kMaxRequest, kMaxResponse, options);
  const pid_t child = Fork([&] {
    MappedChannel caller = MappedChannel::Open(path, 10.0);
    std::vector<double> req(kMaxRequest, 0.25), resp(kMaxResponse);
    for (int k = 0; k < 100; ++k) caller.Call(1, req.data(), kMaxRequest, resp.data(), kMaxResponse);
    ::raise(SIGKILL);
    return 0;
  });
  std::vector<double> req(kMaxRequest), resp(kMaxResponse, 2.0);
  for (int k = 0; k < 100; ++k) {
    int n = 0;
    ASSERT_EQ(ch.Receive(req.data(), kMaxRequest, &n), 1);
    ch.Reply(resp.data(), kMaxResponse);
  }
  int n = 0;
  ExpectError([&] { ch.Receive(req.data(), kMaxRequest, &n); },
              {path, "peer process (pid " + std::to_string(child) + ") exited", "waiting for request #101"});
  EXPECT_EQ(WaitExitCode(child), 1000 + SIGKILL);
}

// A live peer that stops answering: the caller gives up after its (short) timeout, saying so.
TEST(MappedChannel, SilentPeerTimesOut) {
  MappedChannelOptions options;
  options.timeout = 0.3;
  options.liveness_period = 0.02;
  const std::string path = UniquePath("silent");
  MappedChannel ch = MappedChannel::Create(path, 4, 4, options);
  const pid_t child = Fork([&] {
    MappedChannel server = MappedChannel::Open(path, 10.0);
    double req[4];
    int n = 0;
    server.Receive(req, 4, &n);
    ::pause();  // alive, never replies
    return 0;
  });
  const double req[4] = {1, 2, 3, 4};
  double resp[4];
  ExpectError([&] { ch.Call(2, req, 4, resp, 4); },
              {path, "no answer from the peer within 0.3 s", "the response to request #1"});
  ::kill(child, SIGKILL);
  EXPECT_EQ(WaitExitCode(child), 1000 + SIGKILL);
}

// The server closes instead of answering: the caller's Call fails at once with that reason.
TEST(MappedChannel, PeerClosingDuringCallIsAnError) {
  const std::string path = UniquePath("closing");
  MappedChannel ch = MappedChannel::Create(path, 4, 4);
  std::thread server([&] {
    MappedChannel s = MappedChannel::Open(path, 10.0);
    double req[4];
    int n = 0;
    s.Receive(req, 4, &n);
    s.Close();
  });
  const double req[4] = {1, 2, 3, 4};
  double resp[4];
  ExpectError([&] { ch.Call(0, req, 4, resp, 4); },
              {path, "the peer closed the channel before answering request #1 (tag 0)"});
  server.join();
  ExpectError(
      [&] {
        ch.Close();
        ch.Call(0, req, 4, resp, 4);
      },
      {path, "Call on a closed channel"});
}

// Sizes beyond the declared capacities, or a reply of another size than expected, are errors
// on the side that made them (and the caller is told about a wrong reply size at once).
TEST(MappedChannel, SizesLargerThanDeclaredAreErrors) {
  const std::string path = UniquePath("sizes");
  ExpectError([&] { MappedChannel::Create(path, -1, 4); },
              {path, "max_request: expected a number of doubles in [0, 16777216], got -1"});
  MappedChannel ch = MappedChannel::Create(path, 8, 4);
  EXPECT_EQ(ch.max_request(), 8);
  EXPECT_EQ(ch.max_response(), 4);
  std::vector<double> big(16, 1.0), resp(16);
  ExpectError([&] { ch.Call(0, big.data(), 9, resp.data(), 4); },
              {path, "request size expected in [0, 8] doubles (the declared max_request), got 9"});
  ExpectError([&] { ch.Call(0, big.data(), 8, resp.data(), 5); },
              {path, "response size expected in [0, 4] doubles (the declared max_response), got 5"});
  ExpectError([&] { ch.Call(-2, big.data(), 8, resp.data(), 4); }, {"tag must be >= 0, got -2"});

  std::string caller_error;
  std::thread caller([&] {
    MappedChannel c = MappedChannel::Open(path, 10.0);
    try {
      c.Call(7, big.data(), 8, resp.data(), 4);  // the server's buffer holds only 5
    } catch (const Error& e) {
      caller_error = e.what();
    }
    try {
      c.Call(8, big.data(), 2, resp.data(), 4);  // the server replies 3 doubles
    } catch (const Error& e) {
      caller_error += "|";
      caller_error += e.what();
    }
  });
  double small[5];
  int n = 0;
  ExpectError([&] { ch.Receive(small, 5, &n); },
              {path, "request #1 (tag 7) holds 8 doubles, more than the receive buffer (5)"});
  ExpectError([&] { ch.Reply(resp.data(), 4); }, {"Reply without a received request"});
  // Nothing was replied to request #1, so the caller times out... unless we close; instead the
  // server answers it properly after all, then mis-sizes the answer to request #2.
  ASSERT_EQ(ch.Receive(big.data(), 16, &n), 7);  // the same request, read with a big buffer
  EXPECT_EQ(n, 8);
  ch.Reply(resp.data(), 4);
  ASSERT_EQ(ch.Receive(big.data(), 16, &n), 8);
  ExpectError([&] { ch.Reply(resp.data(), 5); },
              {"response size expected in [0, 4] doubles (the declared max_response), got 5"});
  ExpectError([&] { ch.Reply(resp.data(), 3); }, {"Reply to request #2 (tag 8): the caller expects 4 doubles, got 3"});
  caller.join();
  EXPECT_EQ(caller_error, "|mapped channel '" + path +
                              "': response to request #2 (tag 8): expected 4 doubles, the peer "
                              "replied 3");
}

// Files at the path that are not a live, free channel of this version are refused clearly.
TEST(MappedChannel, ForeignStaleCorruptOrBusyFilesAreErrors) {
  // 1. No file at all.
  const std::string missing = UniquePath("missing");
  ExpectError([&] { MappedChannel::Open(missing, 0.05); }, {missing, "no channel file appeared within 0.05 s"});

  // 2. A foreign file (bad magic) and a tiny one.
  const std::string foreign = UniquePath("foreign");
  {
    std::ofstream f(foreign, std::ios::binary);
    f << std::string(4096, 'x');
  }
  ExpectError([&] { MappedChannel::Open(foreign, 1.0); },
              {foreign,
               "not a Ferro channel file (magic 0x7878787878787878, expected "
               "0x50414d4f52524546)"});
  {
    std::ofstream f(foreign, std::ios::binary | std::ios::trunc);
    f << "FERRO";
  }
  ExpectError([&] { MappedChannel::Open(foreign, 1.0); },
              {foreign, "not a Ferro channel file: 5 bytes, smaller than the"});
  ::unlink(foreign.c_str());

  // 3. Another layout version, and a header inconsistent with the file size.
  const std::string path = UniquePath("version");
  MappedChannel ch = MappedChannel::Create(path, 8, 8);
  const int fd = ::open(path.c_str(), O_RDWR);
  ASSERT_GE(fd, 0);
  const std::uint32_t v2 = 2, v1 = 1;
  ASSERT_EQ(::pwrite(fd, &v2, sizeof(v2), 8), static_cast<ssize_t>(sizeof(v2)));
  ExpectError([&] { MappedChannel::Open(path, 1.0); }, {path, "channel layout version 2, expected 1"});
  ASSERT_EQ(::pwrite(fd, &v1, sizeof(v1), 8), static_cast<ssize_t>(sizeof(v1)));
  const std::int32_t huge = 1000;
  ASSERT_EQ(::pwrite(fd, &huge, sizeof(huge), 24), static_cast<ssize_t>(sizeof(huge)));  // max_request
  ExpectError([&] { MappedChannel::Open(path, 1.0); }, {path, "corrupt channel header"});
  const std::int32_t eight = 8;
  ASSERT_EQ(::pwrite(fd, &eight, sizeof(eight), 24), static_cast<ssize_t>(sizeof(eight)));
  ::close(fd);

  // 4. Busy: a second opener is refused.
  MappedChannel first = MappedChannel::Open(path, 1.0);
  ExpectError([&] { MappedChannel::Open(path, 1.0); },
              {path, "already opened by process " + std::to_string(::getpid())});

  // 5. Stale: left behind by a creator that exited without cleaning up, or closed by it.
  const std::string stale = UniquePath("stale");
  const pid_t child = Fork([&] {
    MappedChannel c = MappedChannel::Create(stale, 8, 8);
    std::fflush(nullptr);
    ::_exit(0);  // no destructor: the file stays, marked attached
    return 0;
  });
  ASSERT_EQ(WaitExitCode(child), 0);
  ExpectError([&] { MappedChannel::Open(stale, 1.0); },
              {stale, "stale channel: its creator (pid " + std::to_string(child) + ") has exited"});
  ::unlink(stale.c_str());
  std::string closed_path = UniquePath("closed");
  MappedChannel closed = MappedChannel::Create(closed_path, 8, 8);
  closed.Close();
  ExpectError([&] { MappedChannel::Open(closed_path, 1.0); }, {closed_path, "stale channel: closed by its creator"});
}

// The creator removes the file when it goes away; bad options are refused.
TEST(MappedChannel, CreatorRemovesFileAndOptionsAreChecked) {
  const std::string path = UniquePath("lifetime");
  {
    MappedChannel ch = MappedChannel::Create(path, 1, 1);
    MappedChannel moved = std::move(ch);
    EXPECT_EQ(::access(path.c_str(), F_OK), 0);
  }
  EXPECT_NE(::access(path.c_str(), F_OK), 0);
  MappedChannelOptions bad;
  bad.timeout = 0.0;
  ExpectError([&] { MappedChannel::Create(path, 1, 1, bad); }, {"timeout: expected a number > 0 in s, got 0"});
  bad = {};
  bad.spin_time = 1.0;
  ExpectError([&] { MappedChannel::Create(path, 1, 1, bad); }, {"spin_time: expected a number in"});
}

// ----------------------------------------------------------------------------------------------
// ChildProcess

// The helper "test" below is the peer program of EndToEndWithSpawnedProgram: this test binary
// re-executed with a filter and the channel path in the environment. Skipped otherwise.
constexpr const char* kPeerEnv = "FERRO_MAPPED_CHANNEL_PEER";

TEST(MappedChannelPeerProgram, Serve) {
  const char* path = std::getenv(kPeerEnv);
  if (path == nullptr) GTEST_SKIP() << "only run as the peer of EndToEndWithSpawnedProgram";
  MappedChannel ch = MappedChannel::Open(path, 10.0);
  std::vector<double> req(kMaxRequest), resp(kMaxResponse);
  int count = 0;
  for (;;) {
    int n = 0;
    const int tag = ch.Receive(req.data(), kMaxRequest, &n);
    if (tag == MappedChannel::kPeerClosed) break;
    Serve(tag, req.data(), n, resp.data(), ResponseSize(tag));
    ch.Reply(resp.data(), ResponseSize(tag));
    ++count;
  }
  std::printf("served %d requests\n", count);
}

// The deployment of `ferro run --deployment mapped`: a separately started program answers over
// the channel; its output goes to a log file and it exits cleanly when the caller closes.
TEST(ChildProcess, EndToEndWithSpawnedProgram) {
  const std::string path = UniquePath("spawned");
  const std::string log = UniquePath("spawned.log");
  MappedChannel ch = MappedChannel::Create(path, kMaxRequest, kMaxResponse);
  ::setenv(kPeerEnv, path.c_str(), 1);
  ChildProcess peer =
      ChildProcess::Spawn("/proc/self/exe", {"--gtest_filter=MappedChannelPeerProgram.Serve"}, ChildOptions{log});
  ::unsetenv(kPeerEnv);
  RequestStream stream;
  std::vector<double> req(kMaxRequest), resp(kMaxResponse), want(kMaxResponse);
  constexpr int kCalls = 2000;
  for (int k = 0; k < kCalls; ++k) {
    int n = 0;
    const int tag = stream.Next(req.data(), &n);
    ch.Call(tag, req.data(), n, resp.data(), ResponseSize(tag));
    Serve(tag, req.data(), n, want.data(), ResponseSize(tag));
    ASSERT_EQ(std::memcmp(resp.data(), want.data(), sizeof(double) * static_cast<std::size_t>(ResponseSize(tag))), 0)
        << "round trip " << k;
  }
  ch.Close();
  const ChildExit e = peer.WaitOrKill(30.0);
  EXPECT_TRUE(e.ok()) << e.Describe();
  std::ifstream in(log);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_NE(text.str().find("served 2000 requests"), std::string::npos) << text.str();
  EXPECT_NE(text.str().find("[  PASSED  ] 1 test"), std::string::npos) << text.str();
  ::unlink(log.c_str());
}

TEST(ChildProcess, ReportsExitCodeAndSignal) {
  ChildProcess a = ChildProcess::Spawn("sh", {"-c", "exit 3"});
  const ChildExit ea = a.WaitOrKill(30.0);
  EXPECT_TRUE(ea.exited);
  EXPECT_EQ(ea.code, 3);
  EXPECT_EQ(ea.Describe(), "exit code 3");
  ChildProcess b = ChildProcess::Spawn("/bin/sh", {"-c", "kill -TERM $$"});
  const ChildExit eb = b.WaitOrKill(30.0);
  EXPECT_TRUE(eb.signaled);
  EXPECT_EQ(eb.signal, SIGTERM);
  EXPECT_FALSE(eb.ok());
}

TEST(ChildProcess, MissingProgramIsAnError) {
  ExpectError([] { ChildProcess::Spawn("/nonexistent/ferro-peer", {}); },
              {"cannot start '/nonexistent/ferro-peer': No such file or directory"});
  ExpectError([] { ChildProcess::Spawn("sh", {}, ChildOptions{"/nonexistent/dir/log"}); },
              {"cannot open its log file '/nonexistent/dir/log'"});
}

// A child that overruns its time is killed and reported; a child owned by a scope that unwinds
// (the parent threw) is killed too, leaving no orphan.
TEST(ChildProcess, OverrunAndUnwindingKillTheChild) {
  ChildProcess slow = ChildProcess::Spawn("sleep", {"30"});
  const pid_t slow_pid = slow.pid();
  ExpectError([&] { slow.WaitOrKill(0.1); },
              {"'sleep' (pid " + std::to_string(slow_pid) + ") did not finish within 0.1 s"});
  EXPECT_FALSE(slow.Running());
  EXPECT_TRUE(slow.exit_status().signaled);
  EXPECT_EQ(::kill(slow_pid, 0), -1);  // reaped: the pid is gone

  pid_t orphan = -1;
  try {
    ChildProcess c = ChildProcess::Spawn("sleep", {"30"});
    orphan = c.pid();
    EXPECT_TRUE(c.Running());
    throw Error("the parent fails");
  } catch (const Error&) {
  }
  ASSERT_GT(orphan, 0);
  EXPECT_EQ(::kill(orphan, 0), -1);
}

// Pinning the two programs to different cores (docs/performance.md, "Mapped exchange").
TEST(ChildProcess, CpuAffinityPinsAndRejectsBadCpus) {
  EXPECT_GE(AvailableCpus(), 1);
  const pid_t child = Fork([] {
    SetCpuAffinity(0, 0);
    return ::sched_getcpu() == 0 && AvailableCpus() == 1 ? 0 : 1;
  });
  EXPECT_EQ(WaitExitCode(child), 0);
  ExpectError([] { SetCpuAffinity(0, -1); }, {"cpu affinity: expected a CPU in [0, ", "got -1"});
  ExpectError([] { SetCpuAffinity(0, 100000); }, {"got 100000"});
}

}  // namespace
}  // namespace ferro::cosim
