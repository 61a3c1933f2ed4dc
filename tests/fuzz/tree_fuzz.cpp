#include <string>

#include "coulomb/core/errors.h"
#include "coulomb/decision/tree.h"
#include "fuzz_theta.h"

extern "C" int LLVMFuzzerTestOneInput(const unsigned char* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const auto tree = coulomb::parse_tree(text, "fuzz.xml", coulomb::fuzz::theta());
    coulomb::TreeDecision d;
    tree->decide(coulomb::ArplWorld{}, d);  // a tree that loads always decides
    coulomb::tree_to_dot(*tree);
  } catch (const coulomb::ConfigError&) {
  }
  return 0;
}
