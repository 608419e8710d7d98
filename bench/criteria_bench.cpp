// Benchmarks of sim/criteria and sim/testdata: CFC filtering and every criterion for 50 channels
// of 10 kHz data over 0.3 s (a full seat test's channel count), and ISO/TS 18571 for 2,048-sample
// curve pairs and for a 1.5-million-sample reference against 600 samples.
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "sim/core/units.h"
#include "sim/criteria/acceleration_clip.h"
#include "sim/criteria/cfc_filter.h"
#include "sim/criteria/dri.h"
#include "sim/criteria/evaluate_criteria.h"
#include "sim/criteria/hic.h"
#include "sim/testdata/iso18571.h"

namespace {

constexpr size_t kSamples = 3001;  // 0.3 s at 10 kHz
constexpr double kDt = 1e-4;

std::vector<double> signal(int channel) {
  std::vector<double> v(kSamples);
  for (size_t k = 0; k < kSamples; ++k) {
    const double t = static_cast<double>(k) * kDt;
    v[k] = 400.0 * std::exp(-std::pow((t - 0.08 - 0.001 * channel) / 0.015, 2)) +
           20.0 * std::sin(2.0 * sim::kPi * (300.0 + channel) * t);
  }
  return v;
}

void BM_CfcFilter50Channels(benchmark::State& state) {
  std::vector<std::vector<double>> channels;
  for (int c = 0; c < 50; ++c) channels.push_back(signal(c));
  for (auto _ : state)
    for (const auto& c : channels) benchmark::DoNotOptimize(sim::cfc_filter(c, kDt, sim::Cfc::k1000));
}
BENCHMARK(BM_CfcFilter50Channels)->Unit(benchmark::kMillisecond);

// 50 channels: 4 occupants × (head x/y/z, chest x/y/z, neck Fx/Fz/My, lumbar, 2 femurs, seat pan)
// = 60 roles trimmed to 50, evaluated for FMVSS 208 (every criterion kind at least once).
void BM_EvaluateCriteria50Channels(benchmark::State& state) {
  sim::Recording rec;
  for (size_t k = 0; k < kSamples; ++k) rec.time.push_back(static_cast<double>(k) * kDt);
  sim::CriteriaMapping map;
  using sim::Axis, sim::Body, sim::Kind;
  const struct { Body b; Kind k; Axis a; } roles[] = {
      {Body::Head, Kind::Acceleration, Axis::X},   {Body::Head, Kind::Acceleration, Axis::Y},
      {Body::Head, Kind::Acceleration, Axis::Z},   {Body::Chest, Kind::Acceleration, Axis::X},
      {Body::Chest, Kind::Acceleration, Axis::Y},  {Body::Chest, Kind::Acceleration, Axis::Z},
      {Body::UpperNeck, Kind::Force, Axis::X},     {Body::UpperNeck, Kind::Force, Axis::Z},
      {Body::UpperNeck, Kind::Moment, Axis::Y},    {Body::Lumbar, Kind::Force, Axis::Z},
      {Body::FemurLeft, Kind::Force, Axis::Z},     {Body::FemurRight, Kind::Force, Axis::Z},
      {Body::SeatPan, Kind::Acceleration, Axis::Z}};
  int n = 0;
  for (int occ = 0; occ < 4 && n < 50; ++occ)
    for (const auto& r : roles) {
      if (n == 50) break;
      const std::string name = "o" + std::to_string(occ) + "." + sim::body_name(r.b) + "." + sim::axis_name(r.a);
      const size_t i = rec.add_channel(name, "x", "bench", "x");
      rec.channels[i].values = signal(n++);
      map.roles.push_back({name, "o" + std::to_string(occ), r.b, r.k, r.a, "", std::nullopt, false, 1.0});
    }
  const sim::Regulation& reg = sim::find_regulation("fmvss208");
  for (auto _ : state) {
    sim::evaluate_criteria(rec, map, reg);
    benchmark::DoNotOptimize(rec.criteria.data());
  }
}
BENCHMARK(BM_EvaluateCriteria50Channels)->Unit(benchmark::kMillisecond);

void BM_Hic15(benchmark::State& state) {
  std::vector<double> t(kSamples), a = signal(0);
  for (size_t k = 0; k < kSamples; ++k) t[k] = static_cast<double>(k) * kDt;
  for (double& x : a) x = std::abs(x);
  for (auto _ : state) benchmark::DoNotOptimize(sim::hic(t, a, sim::kHic15Window));
}
BENCHMARK(BM_Hic15)->Unit(benchmark::kMicrosecond);

void BM_Iso18571_2048(benchmark::State& state) {
  std::vector<double> t(2048), ref(2048), cmp(2048);
  for (size_t k = 0; k < 2048; ++k) {
    t[k] = static_cast<double>(k) * kDt;
    ref[k] = std::exp(-std::pow((t[k] - 0.08) / 0.02, 2));
    cmp[k] = 1.1 * std::exp(-std::pow((t[k] - 0.083) / 0.021, 2)) + 0.02 * std::sin(700.0 * t[k]);
  }
  for (auto _ : state) benchmark::DoNotOptimize(sim::iso18571_rating_uniform(ref, cmp, kDt));
}
BENCHMARK(BM_Iso18571_2048)->Unit(benchmark::kMillisecond);

// A 1.5-million-sample reference (3 s at 500 kHz) against a 600-sample comparison over the same
// 3 s: rated on the capped grid of kIso18571MaxPoints points (docs/test-data.md). Before the cap
// the grid took the reference's step (1.5 million points) and DTW a band matrix of doubles.
void BM_Iso18571_LongReference(benchmark::State& state) {
  std::vector<double> rt(1500000), rv(1500000), ct(600), cv(600);
  auto f = [](double t) { return std::exp(-std::pow((t - 1.5) / 0.3, 2)) + 0.05 * std::sin(40.0 * t); };
  for (size_t k = 0; k < rt.size(); ++k) rt[k] = static_cast<double>(k) * 2e-6, rv[k] = f(rt[k]);
  for (size_t k = 0; k < ct.size(); ++k) ct[k] = static_cast<double>(k) * 3.0 / 599.0, cv[k] = 1.1 * f(ct[k] - 0.01);
  for (auto _ : state) benchmark::DoNotOptimize(sim::iso18571_rating(rt, rv, ct, cv));
}
BENCHMARK(BM_Iso18571_LongReference)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
