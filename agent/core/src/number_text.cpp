#include "coulomb/core/number_text.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace coulomb {

std::string fixed_text(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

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

std::optional<double> strict_decimal(const std::string& text) {
  if (text.empty() || text.find_first_of("xX") != std::string::npos) return std::nullopt;
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(text.c_str(), &end);
  const bool lost = errno == ERANGE && (v == 0.0 || !std::isfinite(v));
  if (end != text.c_str() + text.size() || lost || !std::isfinite(v)) return std::nullopt;
  return v;
}

}  // namespace coulomb
