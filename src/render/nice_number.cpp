#include "nice_number.hpp"

#include <cassert>
#include <cmath>
#include <cstdio>

namespace dc::render::detail {

double niceLengthAtMost(double limit) {
  assert(limit > 0.0);
  const double p = std::pow(10.0, std::floor(std::log10(limit)));
  for (double m : {5.0, 2.0, 1.0})
    if (m * p <= limit * (1.0 + 1e-9)) return m * p;
  return p;
}

std::string formatLength(double metres) {
  char buf[32];
  if (metres < 1.0 - 1e-9) {
    std::snprintf(buf, sizeof buf, "%g cm", std::round(metres * 1000.0) / 10.0);
  } else {
    std::snprintf(buf, sizeof buf, "%g m", metres);
  }
  return buf;
}

}  // namespace dc::render::detail
