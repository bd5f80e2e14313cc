#include "http/prometheus_text.h"

#include <sstream>

namespace intent::server {

using observability::ServerMetrics;

namespace {

// A metric family's two comment lines.
void family(std::ostream& out, const char* name, const char* type, const char* help) {
  out << "# HELP " << name << ' ' << help << "\n# TYPE " << name << ' ' << type << '\n';
}

// A family of one unlabelled sample.
template <class Value>
void single(std::ostream& out, const char* name, const char* type, const char* help, const Value& value) {
  family(out, name, type, help);
  out << name << ' ' << value << '\n';
}

void histogram(std::ostream& out, const char* name, const char* help, const observability::LatencyHistogram& h) {
  family(out, name, "histogram", help);
  h.write(out, name);
}

// The HTTP side's counters and histograms (ServerMetrics).
void serverFamilies(std::ostream& out, const ServerMetrics& m) {
  family(out, "intent_http_responses_total", "counter", "HTTP responses by status code (code 0: any other).");
  for (std::size_t i = 0; i < ServerMetrics::kCodes.size(); ++i)
    out << "intent_http_responses_total{code=\"" << ServerMetrics::kCodes[i] << "\"} " << m.responses[i].load() << '\n';
  single(out, "intent_http_connections", "gauge", "Open HTTP connections.", m.http_connections.load());
  single(out, "intent_stream_clients", "gauge", "Connected WebSocket /v1/stream clients.", m.stream_clients.load());
  single(out, "intent_stream_messages_sent_total", "counter", "Stream messages written.",
         m.stream_messages_sent.load());
  single(out, "intent_stream_messages_replaced_total", "counter",
         "Snapshots a slow client skipped (newer one replaced it).", m.stream_messages_replaced.load());
  single(out, "intent_stream_bytes_sent_total", "counter", "Stream message payload bytes written, all clients.",
         m.stream_bytes_sent.load());
  single(out, "intent_ticks_late_total", "counter",
         "Clock ticks that started more than one period after they were due.", m.ticks_late.load());
  single(out, "intent_tick_periods_dropped_total", "counter",
         "Clock periods given up after falling over a second behind.", m.tick_periods_dropped.load());
  single(out, "intent_detections_posted_total", "counter", "Detection frames accepted by POST /v1/detections.",
         m.detections_posted.load());
  single(out, "intent_detections_rejected_total", "counter", "Detection frames refused because the queue was full.",
         m.detections_rejected.load());
  histogram(out, "intent_stream_latency_ms",
            "From a tick taking its camera frames to its stream message written, per client.", m.stream_latency);
  histogram(out, "intent_arrival_stream_latency_ms",
            "From posted detections or a DDS belief reaching the pipeline to the first stream message carrying "
            "them written, per client.",
            m.arrival_stream_latency);
  histogram(out, "intent_tick_duration_ms", "Wall time of each live pipeline tick.", m.tick_duration);
}

// The latest snapshot's pipeline figures: progress, refusals, stage latencies, agents.
void pipelineFamilies(std::ostream& out, const Snapshot& s) {
  single(out, "intent_pipeline_tick", "counter", "Snapshots published since start.", s.tick);
  single(out, "intent_site_time_seconds", "gauge", "Site time of the latest snapshot.", s.stamp_s);
  family(out, "intent_pipeline_refusals_total", "counter",
         "Inference updates and path predictions refused (the tick went on without them).");
  out << "intent_pipeline_refusals_total{stage=\"inference\"} " << s.inference_refusals << '\n'
      << "intent_pipeline_refusals_total{stage=\"prediction\"} " << s.prediction_refusals << '\n';
  family(out, "intent_stage_latency_ms", "gauge",
         "Pipeline stage run time (last, mean and max over the last 100 runs).");
  for (const auto& l : s.latencies) {
    out << "intent_stage_latency_ms{stage=\"" << l.stage << "\",stat=\"last\"} " << l.last_ms << '\n'
        << "intent_stage_latency_ms{stage=\"" << l.stage << "\",stat=\"mean\"} " << l.mean_ms << '\n'
        << "intent_stage_latency_ms{stage=\"" << l.stage << "\",stat=\"max\"} " << l.max_ms << '\n';
  }
  std::size_t people = 0, robots = 0;
  for (const auto& a : s.agents) (a.robot ? robots : people)++;
  family(out, "intent_agents", "gauge", "Agents in the latest snapshot.");
  out << "intent_agents{kind=\"person\"} " << people << '\n' << "intent_agents{kind=\"robot\"} " << robots << '\n';
  single(out, "intent_tracks", "gauge", "Fused person tracks.", s.tracks.size());
}

void cameraFamilies(std::ostream& out, const Snapshot& s) {
  family(out, "intent_camera_live", "gauge", "1 when the camera delivered data recently.");
  for (const auto& c : s.cameras) out << "intent_camera_live{camera=\"" << c.id << "\"} " << (c.live ? 1 : 0) << '\n';
  family(out, "intent_camera_rate_hz", "gauge", "Frames per second over the last two seconds.");
  for (const auto& c : s.cameras) out << "intent_camera_rate_hz{camera=\"" << c.id << "\"} " << c.rate_hz << '\n';
}

// The demo's live accuracy against its simulated truth, when there is one.
void accuracyFamilies(std::ostream& out, const Accuracy& a) {
  family(out, "intent_demo_goal_accuracy", "gauge",
         "Share of tracked simulated people whose most likely goal is their true goal.");
  out << "intent_demo_goal_accuracy{window=\"now\"} " << a.goal_accuracy << '\n'
      << "intent_demo_goal_accuracy{window=\"cumulative\"} " << a.goal_accuracy_cumulative << '\n';
  single(out, "intent_demo_tracked_people", "gauge", "Simulated people with a track within 0.75 m.", a.matched_people);
  single(out, "intent_demo_people", "gauge", "Simulated people.", a.truth_people);
  single(out, "intent_demo_position_error_m", "gauge", "Mean distance of matched tracks from the truth.",
         a.mean_position_error_m);
}

}  // namespace

std::string prometheusText(const observability::ServerMetrics& m, const Snapshot* s) {
  std::ostringstream out;
  serverFamilies(out, m);
  if (!s) return out.str();
  pipelineFamilies(out, *s);
  cameraFamilies(out, *s);
  if (s->accuracy.available) accuracyFamilies(out, s->accuracy);
  return out.str();
}

}  // namespace intent::server
