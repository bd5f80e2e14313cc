#include "tracking/appearance.h"

#include <algorithm>
#include <cmath>

namespace intent::tracking {

double bhattacharyyaDistance(std::span<const double> a, std::span<const double> b) {
  if (a.empty() || a.size() != b.size()) return 1.0;
  double coefficient = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) coefficient += std::sqrt(a[i] * b[i]);
  // Rounding can push the coefficient of identical histograms a hair above 1.
  return std::sqrt(std::max(0.0, 1.0 - coefficient));
}

void blendAppearance(Appearance& a, std::span<const double> b, double rate) {
  if (b.empty()) return;
  if (a.size() != b.size()) {
    a.assign(b.begin(), b.end());
    return;
  }
  for (std::size_t i = 0; i < a.size(); ++i) a[i] = (1.0 - rate) * a[i] + rate * b[i];
}

}  // namespace intent::tracking
