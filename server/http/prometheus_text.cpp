#include "http/prometheus_text.h"

#include <sstream>

namespace intent::server {

using observability::ServerMetrics;

std::string prometheusText(const observability::ServerMetrics& m, const Snapshot* s) {
  std::ostringstream out;
  out << "# HELP intent_http_responses_total HTTP responses by status code (code 0: any other).\n"
         "# TYPE intent_http_responses_total counter\n";
  for (std::size_t i = 0; i < observability::ServerMetrics::kCodes.size(); ++i)
    out << "intent_http_responses_total{code=\"" << observability::ServerMetrics::kCodes[i] << "\"} "
        << m.responses[i].load() << '\n';
  out << "# HELP intent_http_connections Open HTTP connections.\n# TYPE intent_http_connections gauge\n"
      << "intent_http_connections " << m.http_connections.load() << '\n'
      << "# HELP intent_stream_clients Connected WebSocket /v1/stream clients.\n# TYPE intent_stream_clients gauge\n"
      << "intent_stream_clients " << m.stream_clients.load() << '\n'
      << "# HELP intent_stream_messages_sent_total Stream messages written.\n# TYPE intent_stream_messages_sent_total "
         "counter\n"
      << "intent_stream_messages_sent_total " << m.stream_messages_sent.load() << '\n'
      << "# HELP intent_stream_messages_replaced_total Snapshots a slow client skipped (newer one replaced it).\n"
         "# TYPE intent_stream_messages_replaced_total counter\n"
      << "intent_stream_messages_replaced_total " << m.stream_messages_replaced.load() << '\n'
      << "# HELP intent_stream_bytes_sent_total Stream message payload bytes written, all clients.\n"
         "# TYPE intent_stream_bytes_sent_total counter\n"
      << "intent_stream_bytes_sent_total " << m.stream_bytes_sent.load() << '\n'
      << "# HELP intent_ticks_late_total Clock ticks that started more than one period after they were due.\n"
         "# TYPE intent_ticks_late_total counter\n"
      << "intent_ticks_late_total " << m.ticks_late.load() << '\n'
      << "# HELP intent_tick_periods_dropped_total Clock periods given up after falling over a second behind.\n"
         "# TYPE intent_tick_periods_dropped_total counter\n"
      << "intent_tick_periods_dropped_total " << m.tick_periods_dropped.load() << '\n'
      << "# HELP intent_detections_posted_total Detection frames accepted by POST /v1/detections.\n"
         "# TYPE intent_detections_posted_total counter\n"
      << "intent_detections_posted_total " << m.detections_posted.load() << '\n'
      << "# HELP intent_detections_rejected_total Detection frames refused because the queue was full.\n"
         "# TYPE intent_detections_rejected_total counter\n"
      << "intent_detections_rejected_total " << m.detections_rejected.load() << '\n'
      << "# HELP intent_stream_latency_ms From a tick taking its camera frames to its stream message written, per "
         "client.\n"
         "# TYPE intent_stream_latency_ms histogram\n";
  m.stream_latency.write(out, "intent_stream_latency_ms");
  out << "# HELP intent_arrival_stream_latency_ms From posted detections or a DDS belief reaching the pipeline to "
         "the first stream message carrying them written, per client.\n"
         "# TYPE intent_arrival_stream_latency_ms histogram\n";
  m.arrival_stream_latency.write(out, "intent_arrival_stream_latency_ms");
  out << "# HELP intent_tick_duration_ms Wall time of each live pipeline tick.\n"
         "# TYPE intent_tick_duration_ms histogram\n";
  m.tick_duration.write(out, "intent_tick_duration_ms");
  if (!s) return out.str();
  out << "# HELP intent_pipeline_tick Snapshots published since start.\n# TYPE intent_pipeline_tick counter\n"
      << "intent_pipeline_tick " << s->tick << '\n'
      << "# HELP intent_site_time_seconds Site time of the latest snapshot.\n# TYPE intent_site_time_seconds gauge\n"
      << "intent_site_time_seconds " << s->stamp_s << '\n';
  out << "# HELP intent_pipeline_refusals_total Inference updates and path predictions refused (the tick went on "
         "without them).\n# TYPE intent_pipeline_refusals_total counter\n"
      << "intent_pipeline_refusals_total{stage=\"inference\"} " << s->inference_refusals << '\n'
      << "intent_pipeline_refusals_total{stage=\"prediction\"} " << s->prediction_refusals << '\n';
  out << "# HELP intent_stage_latency_ms Pipeline stage run time (last, mean and max over the last 100 runs).\n"
         "# TYPE intent_stage_latency_ms gauge\n";
  for (const auto& l : s->latencies) {
    out << "intent_stage_latency_ms{stage=\"" << l.stage << "\",stat=\"last\"} " << l.last_ms << '\n'
        << "intent_stage_latency_ms{stage=\"" << l.stage << "\",stat=\"mean\"} " << l.mean_ms << '\n'
        << "intent_stage_latency_ms{stage=\"" << l.stage << "\",stat=\"max\"} " << l.max_ms << '\n';
  }
  std::size_t people = 0, robots = 0;
  for (const auto& a : s->agents) (a.robot ? robots : people)++;
  out << "# HELP intent_agents Agents in the latest snapshot.\n# TYPE intent_agents gauge\n"
      << "intent_agents{kind=\"person\"} " << people << '\n'
      << "intent_agents{kind=\"robot\"} " << robots << '\n'
      << "# HELP intent_tracks Fused person tracks.\n# TYPE intent_tracks gauge\n"
      << "intent_tracks " << s->tracks.size() << '\n'
      << "# HELP intent_camera_live 1 when the camera delivered data recently.\n# TYPE intent_camera_live gauge\n";
  for (const auto& c : s->cameras) out << "intent_camera_live{camera=\"" << c.id << "\"} " << (c.live ? 1 : 0) << '\n';
  out << "# HELP intent_camera_rate_hz Frames per second over the last two seconds.\n# TYPE intent_camera_rate_hz "
         "gauge\n";
  for (const auto& c : s->cameras) out << "intent_camera_rate_hz{camera=\"" << c.id << "\"} " << c.rate_hz << '\n';
  if (s->accuracy.available) {
    out << "# HELP intent_demo_goal_accuracy Share of tracked simulated people whose most likely goal is their true "
           "goal.\n"
           "# TYPE intent_demo_goal_accuracy gauge\n"
        << "intent_demo_goal_accuracy{window=\"now\"} " << s->accuracy.goal_accuracy << '\n'
        << "intent_demo_goal_accuracy{window=\"cumulative\"} " << s->accuracy.goal_accuracy_cumulative << '\n'
        << "# HELP intent_demo_tracked_people Simulated people with a track within 0.75 m.\n"
           "# TYPE intent_demo_tracked_people gauge\n"
        << "intent_demo_tracked_people " << s->accuracy.matched_people << '\n'
        << "# HELP intent_demo_people Simulated people.\n# TYPE intent_demo_people gauge\n"
        << "intent_demo_people " << s->accuracy.truth_people << '\n'
        << "# HELP intent_demo_position_error_m Mean distance of matched tracks from the truth.\n"
           "# TYPE intent_demo_position_error_m gauge\n"
        << "intent_demo_position_error_m " << s->accuracy.mean_position_error_m << '\n';
  }
  return out.str();
}

}  // namespace intent::server
