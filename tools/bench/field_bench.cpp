// The distance field's cost (map::DistanceField::Compute) on each map given, and on a sparse
// open capped grid like the rolling window's sensed field, the fastest of ROUNDS computations,
// with a checksum of the field's bits so that two builds can be compared for the same result
// as well as the time (run them alternately: tools/bench/ab's way).
//
//   field_bench ROUNDS MAP_OR_SCENARIO...   (a ROS map .yaml, a Moving AI .map, or a scenario)

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "core/rng.hpp"
#include "map/distance_field.hpp"
#include "map/map_io.hpp"
#include "scenario/scenario_io.hpp"

using namespace navbed;

namespace {

map::OccupancyGrid Load(const std::string& path) {
  try {
    return map::LoadMap(path);
  } catch (const std::exception&) {
    return scenario::LoadScenario(path).grid;  // a scenario's known map
  }
}

std::uint64_t Checksum(const std::vector<double>& values) {
  std::uint64_t h = 1469598103934665603ull;
  for (const double v : values) {
    std::uint64_t bits;
    std::memcpy(&bits, &v, sizeof bits);
    h = (h ^ bits) * 1099511628211ull;
  }
  return h;
}

/// The fastest of `rounds` calls of `compute`, ms.
template <typename Compute>
double FastestMs(int rounds, Compute&& compute) {
  double best_ms = 1e30;
  for (int r = 0; r < rounds; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    compute();
    const auto t1 = std::chrono::steady_clock::now();
    best_ms = std::min(best_ms, std::chrono::duration<double, std::milli>(t1 - t0).count());
  }
  return best_ms;
}

// A sparse field as the rolling window makes of a scan's hits each cycle: open ends, capped.
void MeasureSensedLike(int rounds) {
  Rng rng(3);
  map::OccupancyGrid grid(240, 240, 0.05, Vec2::Zero());
  for (int k = 0; k < 300; ++k) {
    grid.SetBlocked(
        Cell{static_cast<int>(rng.UniformInt(20, 219)), static_cast<int>(rng.UniformInt(20, 219))},
        true);
  }
  const map::DistanceFieldOptions options{false, 1.1};
  map::DistanceField field;
  const double best_ms = FastestMs(rounds, [&] { field.Compute(grid, options); });
  std::printf("sparse, open, capped at 1.1 m\t240x240\treused %.3f ms\tchecksum %016llx\n", best_ms,
              static_cast<unsigned long long>(Checksum(field.distances_m())));
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: field_bench ROUNDS MAP_OR_SCENARIO...\n");
    return 2;
  }
  const int rounds = std::max(1, std::atoi(argv[1]));
  MeasureSensedLike(rounds);
  for (int a = 2; a < argc; ++a) {
    const map::OccupancyGrid grid = Load(argv[a]);
    map::DistanceField field;
    const double best_ms = FastestMs(rounds, [&] { field.Compute(grid); });
    // A fresh field each time as well: what a first computation pays (its memory's faults).
    const double cold_ms = FastestMs(rounds, [&] { const map::DistanceField fresh(grid); });
    std::printf("%s\t%dx%d\treused %.3f ms\tfresh %.3f ms\tchecksum %016llx\n", argv[a],
                grid.width(), grid.height(), best_ms, cold_ms,
                static_cast<unsigned long long>(Checksum(field.distances_m())));
  }
  return 0;
}
