#pragma once
// How the World Model layer places the world (thesis §3.2, fig. 3.3). ARPL takes every object
// as vision measures it, relative to the agent. The absolute methods estimate the agent's pose
// in the field from landmarks first, keep objects in field coordinates, and express them back
// in the agent frame the decision layer reads: one layer swapped, the tree and fields untouched.
#include <cstdint>

namespace coulomb {

enum class Localization : std::uint8_t {
  Arpl,            // agent-relative polar: no pose at all (thesis ch. 3)
  TwoFlag,         // the pose from two point landmarks (fig. 3.2), dead-reckoned between fixes
  Trilateration,   // least squares on the distances to three or more point landmarks
  ParticleFilter,  // Monte Carlo localization on landmarks and field-line points
  Count
};
constexpr int kLocalizationCount = static_cast<int>(Localization::Count);

}  // namespace coulomb
