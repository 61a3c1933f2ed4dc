#include "coulomb/core/number_text.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace coulomb {

std::string exact_number_text(double v) {
  char buf[64];
  // Plain decimals for the magnitudes configs hold (a charge of -20, not -2e+01), else %g;
  // either way the fewest digits that read back exactly.
  const double magnitude = std::fabs(v);
  if (std::isfinite(v) && (magnitude == 0.0 || (magnitude >= 1e-4 && magnitude < 1e15))) {
    for (int decimals = 0; decimals <= 20; ++decimals) {
      std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
      if (std::strtod(buf, nullptr) == v) return buf;
    }
  }
  for (int precision = 1; precision <= 17; ++precision) {
    std::snprintf(buf, sizeof buf, "%.*g", precision, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  return buf;
}

}  // namespace coulomb
