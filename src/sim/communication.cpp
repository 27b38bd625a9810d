#include "discoverage/sim/communication.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace dc {
namespace {

std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

}  // namespace

// Distinct tags: the loss and phase generators never share a stream with each other or with the
// dynamics generator (seeded with the seed itself).
std::uint64_t commGeneratorSeed(std::uint64_t seed) { return splitmix64(seed ^ 0x636f6d6d6c6f7373ULL); }
std::uint64_t phaseGeneratorSeed(std::uint64_t seed) { return splitmix64(seed ^ 0x7068617365736565ULL); }

int forgetAfter(const CommConfig& config, double sensor_range, double speed) {
  assert(sensor_range > 0.0 && speed > 0.0 && config.latency >= 0 && config.forget_after >= 0);
  // A robot unheard for r / v iterations may be a whole sensing range away from where it was
  // heard: its old Voronoi cell says nothing about what it explores now.
  const double crossing = std::min(std::ceil(sensor_range / speed), 1e9);
  const int automatic = static_cast<int>(crossing);
  const int chosen = config.forget_after > 0 ? config.forget_after : automatic;
  return std::max(chosen, config.latency + 1);
}

}  // namespace dc
