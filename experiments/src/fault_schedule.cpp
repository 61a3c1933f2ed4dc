#include "fault_schedule.h"

#include <cmath>
#include <random>
#include <stdexcept>

#include "coulomb/core/splitmix.h"

namespace coulomb {
namespace {

// Times on a 0.25 s grid: the schedule reads back exactly from its text.
double on_grid(double t) { return std::round(t * 4.0) / 4.0; }

}  // namespace

std::vector<FaultWindow> competition_faults(std::uint64_t seed, double match_seconds) {
  if (match_seconds < 60) throw std::invalid_argument("a competition fault schedule needs at least a minute of match");
  std::mt19937_64 rng(splitmix64(seed ^ 0xfa017ULL));
  std::vector<FaultWindow> out;
  auto clear = [&](int robot, double from, double to) {
    for (const FaultWindow& w : out)
      if (w.robot == robot && from < w.to + 1.0 && w.from < to + 1.0) return false;
    return true;
  };
  auto draw = [&](int team, FaultType type, double shortest, double longest, LayerId layer) {
    std::uniform_int_distribution<int> player(0, kPlayersPerTeam - 1);
    std::uniform_real_distribution<double> length(shortest, longest);
    std::uniform_real_distribution<double> start(20.0, match_seconds - 20.0 - longest);
    for (int attempt = 0; attempt < 1000; ++attempt) {
      FaultWindow w;
      w.type = type;
      w.robot = team * kPlayersPerTeam + player(rng);
      w.layer = layer;
      w.from = on_grid(start(rng));
      // An exception throws once at its window's first cycle: a window of one cycle's length is enough.
      w.to = type == FaultType::LayerException ? w.from + 0.25 : w.from + std::max(0.25, on_grid(length(rng)));
      if (!clear(w.robot, w.from, w.to)) continue;
      out.push_back(w);
      return;
    }
    throw std::logic_error("no room for a fault window in the schedule");
  };
  for (int team = 0; team < 2; ++team) {
    for (int i = 0; i < 2; ++i) draw(team, FaultType::CameraLoss, 1.0, 5.0, LayerId::Gate);
    for (int i = 0; i < 2; ++i) draw(team, FaultType::CorruptVision, 0.5, 2.0, LayerId::Gate);
    draw(team, FaultType::MotorFault, 1.0, 3.0, LayerId::Gate);
    draw(team, FaultType::IntranetLoss, 2.0, 10.0, LayerId::Gate);
    for (int l = 0; l < kLayerCount; ++l) draw(team, FaultType::LayerException, 0.0, 0.0, static_cast<LayerId>(l));
  }
  return out;
}

}  // namespace coulomb
