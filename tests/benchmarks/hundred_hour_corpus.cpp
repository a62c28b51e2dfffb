// make_hundred_hour_corpus OUT_DIR [FRAMES] [SEED]: writes a synthetic motion library of
// FRAMES frames (default 11,000,000: 25 hours at 120 fps of one dancer, "100 hours" at the
// 30 fps of most libraries) of the shared salsa skeleton (43 joints), for the streamed
// training check of issue 17 (scripts/hundred_hour_training.sh). Each file is one salsa
// take of the shared corpus, tiled, with every moving joint's rotation perturbed by a slow
// oscillation of its own (random axis, up to 6 degrees, 0.1-0.6 Hz) and the dancer moved
// on the floor, so no two files hold the same postures. BVH through the project's writer.

#include <fmt/format.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <numbers>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "core/io/bvh_import.h"
#include "core/io/bvh_writer.h"
#include "tests/support/corpus.h"

namespace {

using namespace chaoreo;

struct Wobble {
  Eigen::Vector3d axis;
  double amplitude;  // radians
  double omega;      // radians per second
  double phase;
};

Clip perturbed(const Clip& take, int frames, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Clip clip = sliceClip(take, 0, frames);
  const double dt = clip.motion.frameTime();
  for (int j = 0; j < clip.skeleton.jointCount(); ++j) {
    Wobble w{Eigen::Vector3d(unit(rng) - 0.5, unit(rng) - 0.5, unit(rng) - 0.5).normalized(),
             unit(rng) * 6.0 * std::numbers::pi / 180.0,
             2.0 * std::numbers::pi * (0.1 + 0.5 * unit(rng)), 2.0 * std::numbers::pi * unit(rng)};
    std::span<Eigen::Quaterniond> rotations = clip.motion.rotations(j);
    // A joint the take never moves (fingers, eyes) stays still, as in the real library.
    double widest = 0;
    for (const Eigen::Quaterniond& q : rotations)
      widest = std::max(widest, q.angularDistance(rotations[0]));
    if (widest < 0.5 * std::numbers::pi / 180.0) continue;
    for (int f = 0; f < frames; ++f) {
      const double angle = w.amplitude * std::sin(w.omega * f * dt + w.phase);
      rotations[f] = rotations[f] * Eigen::Quaterniond(Eigen::AngleAxisd(angle, w.axis));
    }
  }
  const Eigen::Vector3d shift(unit(rng) * 4.0 - 2.0, 0.0, unit(rng) * 4.0 - 2.0);
  if (clip.motion.hasTranslation(0)) {
    for (Eigen::Vector3d& t : clip.motion.translations(0)) t += shift;
  }
  return clip;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << "usage: make_hundred_hour_corpus OUT_DIR [FRAMES] [SEED]\n";
    return 2;
  }
  const std::filesystem::path out = argv[1];
  const long long target = argc > 2 ? std::stoll(argv[2]) : 11'000'000;
  const std::uint64_t seed = argc > 3 ? std::stoull(argv[3]) : 17;
  std::filesystem::create_directories(out);
  std::vector<Clip> takes;
  for (const auto& path : testing::corpusBvhFiles()) {
    if (path.parent_path().filename() == "cmu-salsa-beemsoft") takes.push_back(loadBvh(path));
  }
  // The plan: file k is take k % 4, whole, until the last one, cut to reach the target.
  std::vector<int> lengths;
  long long planned = 0;
  while (planned < target) {
    const int whole = takes[lengths.size() % takes.size()].motion.frameCount();
    const int frames = static_cast<int>(std::min<long long>(whole, target - planned));
    lengths.push_back(frames);
    planned += frames;
  }
  std::atomic<std::size_t> next{0};
  std::atomic<long long> bytes{0};
  const auto work = [&] {
    for (std::size_t k; (k = next.fetch_add(1)) < lengths.size();) {
      const Clip clip = perturbed(takes[k % takes.size()], lengths[k], seed * 1'000'003 + k);
      const std::filesystem::path file = out / fmt::format("take_{:05}.bvh", k);
      saveBvh(file, clip);
      bytes += static_cast<long long>(std::filesystem::file_size(file));
    }
  };
  const unsigned threads = std::max(1u, std::thread::hardware_concurrency());
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < threads; ++t) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
  fmt::print("{} files, {} frames, {:.2f} GB in {}\n", lengths.size(), planned,
             static_cast<double>(bytes.load()) / 1e9, out.string());
  return 0;
}
