// The vector paths side by side (issue 23, engine/vector_path.hpp): for each path this CPU has,
// the lift of the paper's AOR test (20-100 um, about 3,000 disks) and settling boxes of 3,000 and
// 100,000 disks, each run from the same start; prints particle-steps per second, nanoseconds per
// particle-step, each run's state hash (equal on every path, or the program fails) and the
// speed-up over the scalar path. The paths are timed in turn, round after round, and the median
// of the rounds is reported, so that a slow spell of a shared machine falls on every path alike.
//
//   ./build/bench/bench_paths [ROUNDS]     (default 5)
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "bench/scenes.hpp"
#include "engine/vector_path.hpp"
#include "engine/world.hpp"

namespace {

using repose::engine::VectorPath;

struct Scene {
  std::string name;
  repose::engine::WorldDef def;
  std::int64_t steps;
};

struct Run {
  double seconds;
  std::size_t particles;
  std::uint64_t hash;
};

Run run(const Scene& scene, VectorPath path) {
  repose::engine::World world(scene.def);
  world.set_vector_path(path);
  const auto start = std::chrono::steady_clock::now();
  world.run(scene.steps);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return {s, world.particle_count(), world.state_hash()};
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  const int rounds = argc > 1 ? std::atoi(argv[1]) : 5;
  if (rounds < 1) {
    std::fprintf(stderr, "usage: bench_paths [ROUNDS >= 1]\n");
    return 2;
  }
  std::vector<VectorPath> paths;
  for (VectorPath p : repose::engine::kVectorPaths) {
    if (repose::engine::vector_path_supported(p)) paths.push_back(p);
  }
  std::printf("best path on this CPU: %s; %d rounds, medians\n",
              repose::engine::to_string(repose::engine::best_vector_path()), rounds);
  const std::vector<Scene> scenes = {{"lift 20-100 um", repose::bench::lift_world(100e-6), 4000},
                                     {"box 3000", repose::bench::settling_box(3000), 2000},
                                     {"box 100000", repose::bench::settling_box(100000), 100}};
  std::printf("%-16s %-7s %9s %12s %18s %9s\n", "scene", "path", "particles", "ns/particle",
              "state hash", "speed-up");
  bool same = true;
  for (const Scene& scene : scenes) {
    std::vector<std::vector<double>> seconds(paths.size());
    std::vector<Run> last(paths.size());
    for (int r = 0; r < rounds; ++r) {
      for (std::size_t k = 0; k < paths.size(); ++k) {
        last[k] = run(scene, paths[k]);
        seconds[k].push_back(last[k].seconds);
      }
    }
    const double scalar_s = median(seconds[0]);  // paths[0] is scalar
    for (std::size_t k = 0; k < paths.size(); ++k) {
      const double s = median(seconds[k]);
      const double ns =
          s * 1e9 / (static_cast<double>(scene.steps) * static_cast<double>(last[k].particles));
      std::printf("%-16s %-7s %9zu %12.1f   %016llx %8.2fx\n", scene.name.c_str(),
                  repose::engine::to_string(paths[k]), last[k].particles, ns,
                  static_cast<unsigned long long>(last[k].hash), scalar_s / s);
      same = same && last[k].hash == last[0].hash;
    }
  }
  if (!same) {
    std::fprintf(stderr, "bench_paths: the paths' state hashes differ\n");
    return 1;
  }
  return 0;
}
