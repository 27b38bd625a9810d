#pragma once
// Internal: "nice" numbers (1, 2, 2.5, 5 times a power of ten) and their labels.

#include <string>

namespace dc::render::detail {

/// Largest 1, 2 or 5 times a power of ten that is <= limit (> 0).
double niceLengthAtMost(double limit);
/// "50 cm", "1 m", "2.5 m", "10 m".
std::string formatLength(double metres);

}  // namespace dc::render::detail
