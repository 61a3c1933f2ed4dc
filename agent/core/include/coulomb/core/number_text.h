#pragma once
#include <string>

namespace coulomb {
// Decimal text that reads back to exactly `v` with the fewest digits: plain decimals ("-20",
// "0.26") for magnitudes 1e-4 .. 1e15, %g notation beyond. What every file coulomb writes and
// reads again uses, so round trips are exact.
std::string exact_number_text(double v);
}  // namespace coulomb
