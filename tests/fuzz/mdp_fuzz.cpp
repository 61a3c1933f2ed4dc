#include <string>

#include "coulomb/core/errors.h"
#include "coulomb/learning/mdp.h"

// An MDP file, then the same text as a policy for the corridor MDP: each accepted or refused
// with ConfigError.
extern "C" int LLVMFuzzerTestOneInput(const unsigned char* data, std::size_t size) {
  static const coulomb::FiniteMdp corridor = coulomb::load_mdp(std::string(COULOMB_SOURCE_DIR) + "/configs/mdps/corridor.xml");
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const coulomb::FiniteMdp m = coulomb::parse_mdp(text, "fuzz.xml");
    (void)coulomb::uniform_policy(m);
  } catch (const coulomb::ConfigError&) {
  }
  try {
    (void)coulomb::parse_policy(text, "fuzz-policy.xml", corridor);
  } catch (const coulomb::ConfigError&) {
  }
  return 0;
}
