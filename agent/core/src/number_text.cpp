#include "coulomb/core/number_text.h"

#include <cstdio>
#include <cstdlib>

namespace coulomb {

std::string exact_number_text(double v) {
  char buf[40];
  for (int precision = 1; precision <= 17; ++precision) {
    std::snprintf(buf, sizeof buf, "%.*g", precision, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  return buf;
}

}  // namespace coulomb
