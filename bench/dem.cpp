// DEM throughput (issue #4): particle-steps per second on the thesis workload (300 rods = 5,700
// spheres, pH 4 charges) and on ten times it, for 1 and 2 threads, and the saving of switching
// parts of the contact law off on the same packing. Not part of ctest.
//   build/bench/bench_dem [--benchmark_filter=thesis] [--benchmark_min_time=0.5]
// Each benchmark continues the same warmed-up state, so every repetition times the same steps.
#include "dem_workloads.hpp"

#include <benchmark/benchmark.h>

#include <cstdint>
#include <map>
#include <string>
#include <utility>

namespace {

using namespace dem_bench;

// Steps run before timing, so the first contacts, rebuilds and the start-up transient of the
// charges are behind us, and steps per timed iteration.
constexpr std::uint64_t warm_up_steps = 200;
constexpr std::uint64_t steps_per_iteration = 20;

enum class Workload { thesis, x10 };

RodPacking packing_of(Workload w) { return w == Workload::thesis ? thesis_packing() : x10_packing(); }

// The warmed-up state of each workload and law, computed once per process (one thread) and
// shared by the thread counts: benchmark calls the function several times while it sizes the run.
const SceneState<2>& warmed_up_state(Workload workload, Law law) {
  static std::map<std::pair<Workload, Law>, SceneState<2>> cache;
  const auto key = std::make_pair(workload, law);
  auto found = cache.find(key);
  if (found == cache.end()) {
    System<2> system(rod_packing_scene(packing_of(workload), law), {});
    system.run(warm_up_steps);
    found = cache.emplace(key, system.state()).first;
  }
  return found->second;
}

void BM_dem_steps(benchmark::State& state, Workload workload, Law law) {
  SystemSettings settings;
  settings.threads = static_cast<int>(state.range(0));
  System<2> system(warmed_up_state(workload, law), settings);
  const PackingCensus before = census(system);
  const std::uint64_t rebuilds_before = system.neighbour_rebuilds();

  for (auto _ : state) system.run(steps_per_iteration);

  const auto steps = static_cast<double>(state.iterations()) * static_cast<double>(steps_per_iteration);
  const double particle_steps = steps * static_cast<double>(system.particles().size());
  state.counters["particle_steps/s"] = benchmark::Counter(particle_steps, benchmark::Counter::kIsRate);
  // The inverted rate, in seconds (the console shows it with its prefix, e.g. "102ns").
  state.counters["s/particle_step"] =
      benchmark::Counter(particle_steps, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["rebuilds/1000_steps"] =
      1000.0 * static_cast<double>(system.neighbour_rebuilds() - rebuilds_before) / steps;
  state.counters["spheres"] = static_cast<double>(system.particles().size());
  state.counters["contacts"] = static_cast<double>(before.mechanical_contacts);
  state.counters["coulomb_pairs"] = static_cast<double>(before.coulomb_range_pairs);
  state.counters["list_pairs"] = static_cast<double>(before.neighbour_pairs);
  state.SetLabel(system.sphere_features().describe());
}

} // namespace

// Real time: with 2 threads the main thread's CPU time would count only half the work.
BENCHMARK_CAPTURE(BM_dem_steps, thesis_full, Workload::thesis, Law::full)
    ->ArgName("threads")->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_dem_steps, thesis_no_charges, Workload::thesis, Law::no_charges)
    ->ArgName("threads")->Arg(1)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_dem_steps, thesis_normal_only, Workload::thesis, Law::normal_only)
    ->ArgName("threads")->Arg(1)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_dem_steps, x10_full, Workload::x10, Law::full)
    ->ArgName("threads")->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
