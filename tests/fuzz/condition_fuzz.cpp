#include <string>

#include "coulomb/decision/condition.h"

extern "C" int LLVMFuzzerTestOneInput(const unsigned char* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    coulomb::Condition::compile(text).evaluate(coulomb::ArplWorld{});
  } catch (const coulomb::ConditionError&) {
  }
  return 0;
}
