#include <string>

#include "coulomb/supervisor/checkpoint.h"

extern "C" int LLVMFuzzerTestOneInput(const unsigned char* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const auto c = coulomb::decode_checkpoint(text);
  if (c && !(coulomb::decode_checkpoint(coulomb::encode_checkpoint(*c)) == c)) __builtin_trap();
  return 0;
}
