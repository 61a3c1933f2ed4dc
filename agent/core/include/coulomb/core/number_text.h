#pragma once
#include <optional>
#include <string>

namespace coulomb {
// Decimal text that reads back to exactly `v` with the fewest digits: plain decimals ("-20",
// "0.26") for magnitudes 1e-4 .. 1e15, %g notation beyond. What every file coulomb writes and
// reads again uses, so round trips are exact.
std::string exact_number_text(double v);

// `v` with `digits` decimals, for people to read (tables, pages): "0.0051".
std::string fixed_text(double v, int digits);

// The whole of `text` as a finite decimal number, as those files hold it: none for a blank,
// hexadecimal ("0x10"), trailing or embedded bytes, a value lost to range ("1e-400" -> 0,
// "1e999"), NaN or Inf. A subnormal (5e-324) reads back exactly.
std::optional<double> strict_decimal(const std::string& text);
}  // namespace coulomb
