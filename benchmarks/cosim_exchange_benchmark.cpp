/// @file Round-trip latency of the memory-mapped exchange (src/cosim/mapped_channel.h) between
/// two processes, with the payloads of a vehicle–track co-simulation (request: 8 wheels × 13
/// doubles of rail kinematics + 4 header doubles; response: 8 wheels × 8 doubles of contact
/// forces), for each way of waiting, beside the same function called in process.
///
/// Run: ./build/benchmarks/cosim_exchange_benchmark --benchmark_repetitions=3
/// Figures and machine: docs/performance.md, "Mapped exchange".

#include <sched.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "cosim/child_process.h"
#include "cosim/mapped_channel.h"

namespace {

using ferro::cosim::ChannelSync;
using ferro::cosim::MappedChannel;
using ferro::cosim::MappedChannelOptions;

constexpr int kRequest = 8 * 13 + 4;
constexpr int kResponse = 8 * 8;

/* Stand-in for the vehicle side's contact evaluation: cheap, so that the transport dominates. */
void Evaluate(int tag, const double* request, int n_request, double* response, int n_response) {
  for (int j = 0; j < n_response; ++j) response[j] = request[j % n_request] * 0.5 + tag;
}

std::string ChannelPath(const char* name) {
  return std::string(::access("/dev/shm", W_OK) == 0 ? "/dev/shm" : "/tmp") + "/ferro_exchange_bench_" +
         std::to_string(::getpid()) + "_" + name;
}

MappedChannelOptions Options(int variant) {
  MappedChannelOptions o;
  o.timeout = 60.0;
  switch (variant) {
    case 0: o.sync = ChannelSync::kBlock; break;
    case 1:
      o.sync = ChannelSync::kSpinThenBlock;
      o.spin_time = 50e-6;
      break;
    default:
      o.sync = ChannelSync::kSpinThenBlock;
      o.spin_time = 1e-3;
      break;
  }
  return o;
}

const char* VariantName(int variant) {
  switch (variant) {
    case 0: return "mutex+condition";
    case 1: return "atomic, adaptive spin <= 50 us, then block";
    default: return "atomic, adaptive spin <= 1 ms, then block";
  }
}

/* Busy work of the caller between two calls, standing in for a track step's computation. */
void Work(double seconds) {
  if (seconds <= 0.0) return;
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < end) {
  }
}

/* One round trip = Call() in this process, Receive()+Evaluate+Reply() in a forked server; only
   Call() is timed. Arguments: the sync variant, and the caller's work between calls in µs (0: back
   to back; 300: about one step of the travelling-window track, docs/performance.md), which the
   server spends waiting for the next request; and 1 to pin the caller to CPU 0 and the server
   to CPU 1 (SetCpuAffinity), 0 to leave the placement to the scheduler. */
void BM_MappedRoundTrip(benchmark::State& state) {
  const int variant = static_cast<int>(state.range(0));
  const MappedChannelOptions options = Options(variant);
  const std::string path = ChannelPath("rt");
  MappedChannel ch = MappedChannel::Create(path, kRequest, kResponse, options);
  std::fflush(nullptr);
  const pid_t child = ::fork();
  const bool pinned = state.range(2) != 0 && ferro::cosim::AvailableCpus() >= 2;
  if (child == 0) {
    if (pinned) ferro::cosim::SetCpuAffinity(0, 1);
    int rc = 0;
    try {
      MappedChannel server = MappedChannel::Open(path, 10.0, options);
      std::vector<double> req(kRequest), resp(kResponse);
      for (;;) {
        int n = 0;
        const int tag = server.Receive(req.data(), kRequest, &n);
        if (tag == MappedChannel::kPeerClosed) break;
        Evaluate(tag, req.data(), n, resp.data(), kResponse);
        server.Reply(resp.data(), kResponse);
      }
    } catch (const std::exception& e) {
      std::fprintf(stderr, "server: %s\n", e.what());
      rc = 1;
    }
    ::_exit(rc);
  }
  cpu_set_t caller_cpus;  // restored at the end, so that the next benchmark is not pinned
  sched_getaffinity(0, sizeof(caller_cpus), &caller_cpus);
  if (pinned) ferro::cosim::SetCpuAffinity(0, 0);
  std::vector<double> req(kRequest), resp(kResponse);
  for (int i = 0; i < kRequest; ++i) req[static_cast<std::size_t>(i)] = 0.001 * i;
  const double work = 1e-6 * static_cast<double>(state.range(1));
  // Per-call latencies for the percentiles (preallocated; the benchmark runs ≤ 2·10⁶ calls).
  std::vector<double> latency;
  latency.reserve(2'000'000);
  for (auto _ : state) {
    Work(work);
    const auto t0 = std::chrono::steady_clock::now();
    ch.Call(1, req.data(), kRequest, resp.data(), kResponse);
    const auto t1 = std::chrono::steady_clock::now();
    const double dt = std::chrono::duration<double>(t1 - t0).count();
    state.SetIterationTime(dt);
    if (latency.size() < latency.capacity()) latency.push_back(dt);
    benchmark::DoNotOptimize(resp.data());
    req[0] += 1e-9;  // a new request each time, as in a run
  }
  ch.Close();
  sched_setaffinity(0, sizeof(caller_cpus), &caller_cpus);
  int status = 0;
  ::waitpid(child, &status, 0);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) state.SkipWithError("server failed");
  state.SetLabel(VariantName(variant));
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
  // The distribution tells the transport (the fast calls) from the scheduler (the slow ones).
  if (!latency.empty()) {
    std::sort(latency.begin(), latency.end());
    auto pct = [&](double p) {
      return 1e6 * latency[static_cast<std::size_t>(p * static_cast<double>(latency.size() - 1))];
    };
    state.counters["min_us"] = pct(0.0);
    state.counters["p10_us"] = pct(0.1);
    state.counters["p50_us"] = pct(0.5);
    state.counters["p90_us"] = pct(0.9);
  }
}
BENCHMARK(BM_MappedRoundTrip)->ArgsProduct({{0, 1, 2}, {0, 300}, {0, 1}})->UseManualTime()->MinTime(1.0);

/* The in-process deployment: the same evaluation behind a plain call, with the same copies of
   the request and response a transport would make (the lower bound of any exchange). */
void BM_InProcessCall(benchmark::State& state) {
  std::vector<double> req(kRequest), copy(kRequest), resp(kResponse), out(kResponse);
  for (int i = 0; i < kRequest; ++i) req[static_cast<std::size_t>(i)] = 0.001 * i;
  for (auto _ : state) {
    std::memcpy(copy.data(), req.data(), sizeof(double) * kRequest);
    Evaluate(1, copy.data(), kRequest, resp.data(), kResponse);
    std::memcpy(out.data(), resp.data(), sizeof(double) * kResponse);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
    req[0] += 1e-9;
  }
  state.SetLabel("in-process call");
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}
BENCHMARK(BM_InProcessCall)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
