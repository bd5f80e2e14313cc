#include "intent/observability/metrics.h"

namespace intent::observability {

void LatencyHistogram::write(std::ostream& out, const char* name) const {
  std::uint64_t cumulative = 0;
  for (std::size_t i = 0; i < bounds_.size(); ++i) {
    cumulative += counts_[i].load();
    out << name << "_bucket{le=\"" << bounds_[i] << "\"} " << cumulative << '\n';
  }
  cumulative += counts_[bounds_.size()].load();
  out << name << "_bucket{le=\"+Inf\"} " << cumulative << '\n'
      << name << "_sum " << static_cast<double>(sum_us_.load()) / 1000.0 << '\n'
      << name << "_count " << cumulative << '\n';
}

}  // namespace intent::observability
