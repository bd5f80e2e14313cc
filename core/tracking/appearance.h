#pragma once
// A person's appearance as the trackers see it: a normalised histogram (the colour of their box,
// from vision::colourHistogram), compared by the Bhattacharyya distance. Plain numbers, so that
// beliefs can carry it and the tracking code needs no image library.

#include <span>
#include <vector>

namespace intent::tracking {

using Appearance = std::vector<double>;  // sums to 1; empty when unknown

// sqrt(1 - sum_i sqrt(a_i b_i)): 0 for identical histograms, 1 for disjoint ones and when either
// is empty or their sizes differ (nothing known is as good as nothing alike).
double bhattacharyyaDistance(std::span<const double> a, std::span<const double> b);

// a <- (1 - rate) a + rate b: a track's appearance following slow changes (light, pose). An
// empty a, or one of another size (not comparable), becomes b; an empty b changes nothing.
void blendAppearance(Appearance& a, std::span<const double> b, double rate);

}  // namespace intent::tracking
