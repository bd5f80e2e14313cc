#pragma once
// GET /metrics: the HTTP side's counters and the latest snapshot's pipeline figures in the
// Prometheus text exposition format 0.0.4. Hand-written rather than prometheus-cpp (Debian 12's
// prometheus-cpp-dev 1.0.1): the figures already live in observability::ServerMetrics' atomics and
// the snapshot, so a registry would be a second copy of them to keep in step, for one page of text;
// and the -dev package brings civetweb (a second HTTP server beside Beast) and libcurl with it.

#include <string>

#include "intent/observability/metrics.h"
#include "snapshot/snapshot.h"

namespace intent::server {

std::string prometheusText(const observability::ServerMetrics& m, const Snapshot* latest);

}  // namespace intent::server
