#pragma once
#include <string>

namespace coulomb {
// The shortest decimal text that reads back to exactly `v` (at most 17 significant digits):
// what every file coulomb writes and reads again uses, so round trips are exact.
std::string exact_number_text(double v);
}  // namespace coulomb
