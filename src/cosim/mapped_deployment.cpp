#include "cosim/mapped_deployment.h"

#include <cmath>

#include <fmt/format.h>

#include "common/error.h"

namespace ferro::cosim {

namespace {

/* Layouts (doubles): stations [n, s_0 … s_{n−1}]; rail [n, s…, 13 n]; loads [n, 22 n]; EndStep
   [n, s…, 13 n, 4 n]. */
int PackStationsAndRail(const ExchangeBuffers& x, double* out) {
  out[0] = x.n_wheels;
  int k = 1;
  for (int w = 0; w < x.n_wheels; ++w) out[k++] = x.stations[static_cast<size_t>(w)];
  for (int w = 0; w < x.n_wheels; ++w, k += RailKinematics::kSize) x.rail[static_cast<size_t>(w)].Pack(out + k);
  return k;
}
void UnpackStationsAndRail(const double* in, ExchangeBuffers* x) {
  x->n_wheels = static_cast<int>(in[0]);
  FERRO_THROW_UNLESS(x->n_wheels >= 0 && x->n_wheels <= kMaxWheels, "exchange: wheel count out of range");
  int k = 1;
  for (int w = 0; w < x->n_wheels; ++w) x->stations[static_cast<size_t>(w)] = in[k++];
  for (int w = 0; w < x->n_wheels; ++w, k += RailKinematics::kSize) x->rail[static_cast<size_t>(w)].Unpack(in + k);
}
int PackStations(const ExchangeBuffers& x, double* out) {
  out[0] = x.n_wheels;
  for (int w = 0; w < x.n_wheels; ++w) out[1 + w] = x.stations[static_cast<size_t>(w)];
  return 1 + x.n_wheels;
}
void UnpackStations(const double* in, ExchangeBuffers* x) {
  x->n_wheels = static_cast<int>(in[0]);
  FERRO_THROW_UNLESS(x->n_wheels >= 0 && x->n_wheels <= kMaxWheels, "exchange: wheel count out of range");
  for (int w = 0; w < x->n_wheels; ++w) x->stations[static_cast<size_t>(w)] = in[1 + w];
}
int PackLoads(const ExchangeBuffers& x, double* out) {
  out[0] = x.n_wheels;
  int k = 1;
  for (int w = 0; w < x.n_wheels; ++w, k += RailLoad::kSize) x.loads[static_cast<size_t>(w)].Pack(out + k);
  return k;
}
void UnpackLoads(const double* in, ExchangeBuffers* x) {
  FERRO_THROW_UNLESS(static_cast<int>(in[0]) == x->n_wheels, "exchange: wheel count changed");
  int k = 1;
  for (int w = 0; w < x->n_wheels; ++w, k += RailLoad::kSize) x->loads[static_cast<size_t>(w)].Unpack(in + k);
}

/* SetInitialRail and EndStep carry, after the stations and rails, the loads at the sleepers nearest
   to the wheels. */
int PackEndStep(const ExchangeBuffers& x, double* out) {
  int k = PackStationsAndRail(x, out);
  for (int w = 0; w < x.n_wheels; ++w) {
    const SleeperLoad& l = x.sleepers[static_cast<size_t>(w)];
    for (const double v : {l.s, l.pad_lateral, l.pad_vertical, l.foundation}) out[k++] = v;
  }
  return k;
}
void UnpackEndStep(const double* in, ExchangeBuffers* x) {
  UnpackStationsAndRail(in, x);
  int k = 1 + x->n_wheels * (1 + RailKinematics::kSize);
  for (int w = 0; w < x->n_wheels; ++w, k += SleeperLoad::kSize) {
    SleeperLoad& l = x->sleepers[static_cast<size_t>(w)];
    l = {in[k], in[k + 1], in[k + 2], in[k + 3]};
  }
}

}  // namespace

int MaxExchangeRequest() { return 2 + kMaxWheels * (2 + RailKinematics::kSize + SleeperLoad::kSize); }
int MaxExchangeResponse() { return 2 + kMaxWheels * (1 + RailLoad::kSize + 36); }

namespace {
/* CalcLoads carries, after the stations and rails, γ/(βΔt) and the per-wheel Jacobian
   requests; its response carries, after the loads, every wheel's Jacobian (6 × 6). */
int PackCalcRequest(const ExchangeBuffers& x, double* out) {
  int k = PackStationsAndRail(x, out);
  out[k++] = x.velocity_factor;
  for (int w = 0; w < x.n_wheels; ++w) out[k++] = x.want_jacobian[static_cast<size_t>(w)] ? 1.0 : 0.0;
  return k;
}
void UnpackCalcRequest(const double* in, ExchangeBuffers* x) {
  UnpackStationsAndRail(in, x);
  int k = 1 + x->n_wheels * (1 + RailKinematics::kSize);
  x->velocity_factor = in[k++];
  for (int w = 0; w < x->n_wheels; ++w) x->want_jacobian[static_cast<size_t>(w)] = in[k++] != 0.0;
}
int PackLoadsAndJacobians(const ExchangeBuffers& x, double* out) {
  int k = PackLoads(x, out);
  for (int w = 0; w < x.n_wheels; ++w)
    for (int i = 0; i < 36; ++i) out[k++] = x.jacobian[static_cast<size_t>(w)][static_cast<size_t>(i)];
  return k;
}
void UnpackLoadsAndJacobians(const double* in, ExchangeBuffers* x) {
  UnpackLoads(in, x);
  int k = 1 + x->n_wheels * RailLoad::kSize;
  for (int w = 0; w < x->n_wheels; ++w)
    for (int i = 0; i < 36; ++i) x->jacobian[static_cast<size_t>(w)][static_cast<size_t>(i)] = in[k++];
}
}  // namespace

MappedVehicleProxy::MappedVehicleProxy(MappedChannel* channel)
    : channel_(channel),
      request_(static_cast<size_t>(MaxExchangeRequest())),
      response_(static_cast<size_t>(MaxExchangeResponse())) {}

void MappedVehicleProxy::InitialLoads(ExchangeBuffers* x) {
  channel_->Call(static_cast<int>(ExchangeTag::kInitialLoads), request_.data(), 0, response_.data(),
                 MaxExchangeResponse());
  UnpackStations(response_.data(), x);
  UnpackLoads(response_.data() + 1 + x->n_wheels, x);
}

void MappedVehicleProxy::SetInitialRail(const ExchangeBuffers& x) {
  const int n = PackEndStep(x, request_.data());
  channel_->Call(static_cast<int>(ExchangeTag::kSetInitialRail), request_.data(), n, response_.data(), 0);
}

void MappedVehicleProxy::BeginStep(double t, ExchangeBuffers* x) {
  request_[0] = t;
  channel_->Call(static_cast<int>(ExchangeTag::kBeginStep), request_.data(), 1, response_.data(), 1 + kMaxWheels);
  UnpackStations(response_.data(), x);
}

void MappedVehicleProxy::CalcLoads(ExchangeBuffers* x) {
  const int n = PackCalcRequest(*x, request_.data());
  channel_->Call(static_cast<int>(ExchangeTag::kCalcLoads), request_.data(), n, response_.data(),
                 MaxExchangeResponse());
  UnpackLoadsAndJacobians(response_.data(), x);
}

void MappedVehicleProxy::EndStep(const ExchangeBuffers& x) {
  const int n = PackEndStep(x, request_.data());
  channel_->Call(static_cast<int>(ExchangeTag::kEndStep), request_.data(), n, response_.data(), 0);
}

MappedTrack::MappedTrack(MappedChannel* channel)
    : channel_(channel),
      request_(static_cast<size_t>(MaxExchangeRequest())),
      response_(static_cast<size_t>(MaxExchangeResponse())) {}

ExchangeTag MappedTrack::ServeOne(VehicleSide* vehicle, ExchangeBuffers* x) {
  int n = 0;
  const int tag = channel_->Receive(request_.data(), MaxExchangeRequest(), &n);
  if (tag == MappedChannel::kPeerClosed)
    throw NumericalError(
        fmt::format("the track program closed the exchange '{}' before the end of the run (see its "
                    "log, track-server.log, next to the results)",
                    channel_->path()));
  switch (static_cast<ExchangeTag>(tag)) {
    case ExchangeTag::kInitialLoads: {
      vehicle->InitialLoads(x);
      const int k = PackStations(*x, response_.data());
      const int m = PackLoads(*x, response_.data() + k);
      (void)m;  // fixed-size replies: the caller expects exactly this many doubles
      channel_->Reply(response_.data(), MaxExchangeResponse());
      break;
    }
    case ExchangeTag::kSetInitialRail:
      UnpackEndStep(request_.data(), x);
      vehicle->SetInitialRail(*x);
      channel_->Reply(response_.data(), 0);
      break;
    case ExchangeTag::kBeginStep: {
      vehicle->BeginStep(request_[0], x);
      PackStations(*x, response_.data());
      channel_->Reply(response_.data(), 1 + kMaxWheels);
      break;
    }
    case ExchangeTag::kCalcLoads: {
      UnpackCalcRequest(request_.data(), x);
      vehicle->CalcLoads(x);
      PackLoadsAndJacobians(*x, response_.data());
      channel_->Reply(response_.data(), MaxExchangeResponse());
      break;
    }
    case ExchangeTag::kEndStep:
      UnpackEndStep(request_.data(), x);
      vehicle->EndStep(*x);
      channel_->Reply(response_.data(), 0);
      break;
    default: throw NumericalError(fmt::format("exchange '{}': unexpected message tag {}", channel_->path(), tag));
  }
  return static_cast<ExchangeTag>(tag);
}

void MappedTrack::Initialize(VehicleSide* vehicle, ExchangeBuffers* x) {
  FERRO_THROW_UNLESS(ServeOne(vehicle, x) == ExchangeTag::kInitialLoads, "exchange: expected InitialLoads first");
  FERRO_THROW_UNLESS(ServeOne(vehicle, x) == ExchangeTag::kSetInitialRail, "exchange: expected SetInitialRail");
}

track::StepReport MappedTrack::Step(VehicleSide* vehicle, ExchangeBuffers* x) {
  track::StepReport report;
  FERRO_THROW_UNLESS(ServeOne(vehicle, x) == ExchangeTag::kBeginStep, "exchange: expected BeginStep");
  for (;;) {
    const ExchangeTag tag = ServeOne(vehicle, x);
    if (tag == ExchangeTag::kEndStep) break;
    FERRO_THROW_UNLESS(tag == ExchangeTag::kCalcLoads, "exchange: expected CalcLoads or EndStep");
    ++report.iterations;
  }
  return report;
}

long RunTrackProgram(const CoupledModel& model, double duration, MappedChannel* channel) {
  MappedVehicleProxy vehicle(channel);
  ExchangeBuffers x;
  vehicle.InitialLoads(&x);
  std::unique_ptr<FlexibleTrack> track = MakeFlexibleTrack(model, x);
  track->InitializeStatic(x);
  track->SampleState(&x);
  track->CalcSleeperLoads(x.stations, x.n_wheels, &x.sleepers);
  vehicle.SetInitialRail(x);
  const long n = std::lround(std::ceil(duration / model.run.track_time_step - 1e-9));
  for (long k = 1; k <= n; ++k) track->Step(&vehicle, &x);
  return n;
}

}  // namespace ferro::cosim
