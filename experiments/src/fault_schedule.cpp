#include "fault_schedule.h"

#include <cmath>
#include <random>
#include <stdexcept>

#include "coulomb/core/number_text.h"
#include "coulomb/protocol/names.h"

namespace coulomb {
namespace {

std::uint64_t mix(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

// Times on a 0.25 s grid: the schedule reads back exactly from its text.
double on_grid(double t) { return std::round(t * 4.0) / 4.0; }

}  // namespace

std::vector<FaultWindow> competition_faults(std::uint64_t seed, double match_seconds) {
  if (match_seconds < 60) throw std::invalid_argument("a competition fault schedule needs at least a minute of match");
  std::mt19937_64 rng(mix(seed ^ 0xfa017ULL));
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

std::string fault_text(const FaultWindow& w) {
  std::string type;
  switch (w.type) {
    case FaultType::CameraLoss: type = "camera-loss"; break;
    case FaultType::CorruptVision: type = "corrupt-vision"; break;
    case FaultType::MotorFault: type = "motor-fault"; break;
    case FaultType::IntranetLoss: type = "intranet-loss"; break;
    case FaultType::LayerException: type = "exception"; break;
    case FaultType::PowerFailure: type = "power-failure"; break;
  }
  const std::string robot = w.robot < 0 ? "all" : std::string(w.robot < kPlayersPerTeam ? "m" : "c") + std::to_string(w.robot % kPlayersPerTeam + 1);
  std::string text = type + ":" + robot + ":";
  if (w.type == FaultType::LayerException) text += std::string(to_string(w.layer)) + ":";
  return text + exact_number_text(w.from) + "-" + exact_number_text(w.to);
}

}  // namespace coulomb
