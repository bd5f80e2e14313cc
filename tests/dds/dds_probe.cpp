// intent-dds-probe: a DDS peer for the multi-process tests and the measurements in docs/dds.md.
//
//   hostile --camera ID --kind nan|huge|notpd|version|many|million [--count N]
//       publishes N (default 20) beliefs that must be refused, one every 20 ms
//   flood --camera ID --rate HZ --seconds S [--components K] [--cameras N]
//       publishes valid beliefs (K components, default 5) at HZ for S seconds; prints what it sent.
//       With N > 1 the beliefs take turns among cameras cam-000 .. cam-(N-1)
//   beliefs --seconds S
//       takes intent/beliefs for S seconds; prints per camera: count, latency p50/p99 (ms, from
//       the sender's sent_ns), CDR bytes per belief and per second
//   commands --robot NAME --seconds S
//       takes rt/NAME/cmd_vel for S seconds; prints count, rate and latency p50/p99 (ms, from
//       the writer's source timestamp)
//   drive --robot NAME --seconds S
//       publishes a forward Twist on rt/NAME/cmd_vel at 20 Hz for S seconds (an intruder's
//       commands); prints what it sent and how many subscribers ever matched
//
//   --dds-enclave DIR (any mode): join with DDS Security, this SROS2 enclave's identity.
//   --partition P (hostile, flood, beliefs): write (read) beliefs in partition P instead of each
//       camera's own, intent/camera/<id> (read: all of them, intent/camera/*): a camera claiming
//       to be another in its own partition.
//
// One JSON line of results on stdout. Exit 0, 1 when DDS cannot start, 2 on bad arguments, 3
// when DDS Security refuses the mode's reader or writer ({"refused": "..."} on stdout).

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <map>
#include <string>
#include <thread>
#include <vector>

#include <dds/ddsi/ddsi_serdata.h>

#include "belief.h"
#include "intent/dds/belief_codec.h"
#include "intent/dds/belief_partition.h"
#include "intent/dds/dds_entity.h"
#include "intent/dds/wall_clock.h"
#include "ros2_geometry.h"

namespace {

using namespace intent;
using Clock = std::chrono::steady_clock;

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const auto i =
      static_cast<std::size_t>(std::min<double>(v.size() - 1, std::floor(q * static_cast<double>(v.size()))));
  return v[i];
}

std::string arg(int argc, char** argv, const std::string& name, const std::string& fallback = "") {
  for (int i = 2; i + 1 < argc; ++i)
    if (argv[i] == name) return argv[i + 1];
  return fallback;
}

// --partition's value, or `fallback` when it is not given.
std::string partitionOr(int argc, char** argv, const std::string& fallback) {
  for (int i = 2; i + 1 < argc; ++i)
    if (std::string(argv[i]) == "--partition") return argv[i + 1];
  return fallback;
}

tracking::Belief validBelief(double stamp, int components) {
  tracking::Belief b;
  b.stamp_s = stamp;
  for (int k = 0; k < components; ++k) {
    tracking::BeliefComponent c;
    c.gaussian = {1.0 / components, {-10.0 + 2.0 * k, -5.0}, {0.05, 0.0, 0.05}};
    c.velocity_mps = {0.5, 0.0};
    b.components.push_back(c);
  }
  return b;
}

int hostile(const dds::Entity& p, const std::string& camera, const std::string& partition, const std::string& kind,
            int count) {
  dds::Writer<intent_dds_Belief> w(p, &intent_dds_Belief_desc, "intent/beliefs", dds::QosKind::kBeliefs, 0, partition);
  std::vector<intent_dds_BeliefComponent> storage;
  std::vector<intent_dds_BeliefComponent> million;
  int sent = 0;
  std::this_thread::sleep_for(std::chrono::milliseconds(500));  // discovery
  for (int i = 0; i < count; ++i) {
    auto b = validBelief(0.1 * i, 2);
    auto m = dds::toWire(b, camera, static_cast<std::uint64_t>(i + 1), dds::realtimeNs(), storage);
    if (kind == "nan") storage[0].mean[0] = std::nan("");
    else if (kind == "huge") storage[0].covariance[0] = storage[0].covariance[2] = 1e9;
    else if (kind == "notpd") storage[0].covariance[1] = 1.0;
    else if (kind == "version") m.version = 999;
    else if (kind == "many") {  // over the 256 limit, small enough to cross the network
      million.assign(1000, storage[0]);
      m.components._buffer = million.data();
      m.components._length = m.components._maximum = static_cast<std::uint32_t>(million.size());
    } else if (kind == "million") {
      if (million.empty()) million.assign(1000000, storage[0]);
      m.components._buffer = million.data();
      m.components._length = m.components._maximum = static_cast<std::uint32_t>(million.size());
    } else {
      std::fprintf(stderr, "intent-dds-probe: unknown --kind %s\n", kind.c_str());
      return 2;
    }
    sent += w.write(m) ? 1 : 0;
    std::this_thread::sleep_for(std::chrono::milliseconds(kind == "million" ? 200 : 20));
  }
  std::printf("{\"kind\":\"%s\",\"sent\":%d}\n", kind.c_str(), sent);
  return 0;
}

// partition: "" puts each camera's beliefs in its own partition.
int flood(const dds::Entity& p, const std::string& camera, const std::string& partition, double rate, double seconds,
          int components, int cameras) {
  std::vector<std::string> ids;
  for (int c = 0; c < std::max(cameras, 1); ++c) {
    if (cameras <= 1) {
      ids.push_back(camera);
      break;
    }
    char buf[16];  // cam-000, cam-001, ...: each its own instance (the key)
    std::snprintf(buf, sizeof buf, "cam-%03d", c);
    ids.emplace_back(buf);
  }
  std::vector<dds::Writer<intent_dds_Belief>> writers;
  for (const auto& id : ids)
    writers.emplace_back(p, &intent_dds_Belief_desc, "intent/beliefs", dds::QosKind::kBeliefs, 0,
                         partition.empty() ? dds::beliefPartition(id) : partition);
  std::vector<intent_dds_BeliefComponent> storage;
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  const auto start = Clock::now();
  const auto period = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / rate));
  auto next = start;
  std::uint64_t sent = 0;
  while (std::chrono::duration<double>(Clock::now() - start).count() < seconds) {
    const auto b = validBelief(static_cast<double>(sent) / rate, components);
    const std::size_t turn = static_cast<std::size_t>(sent % ids.size());
    sent += writers[turn].write(dds::toWire(b, ids[turn], sent + 1, dds::realtimeNs(), storage)) ? 1 : 0;
    next += period;
    std::this_thread::sleep_until(next);
  }
  std::printf("{\"sent\":%llu,\"rate_hz\":%.1f}\n", static_cast<unsigned long long>(sent),
              static_cast<double>(sent) / seconds);
  return 0;
}

int beliefs(const dds::Entity& p, const std::string& partition, double seconds) {
  dds::Reader<intent_dds_Belief> r(p, &intent_dds_Belief_desc, "intent/beliefs", dds::QosKind::kBeliefs, partition);
  struct Stats {
    std::vector<double> latency_ms;
    std::uint64_t bytes = 0;
  };
  std::map<std::string, Stats> per_camera;
  const auto start = Clock::now();
  while (std::chrono::duration<double>(Clock::now() - start).count() < seconds) {
    ddsi_serdata* data[64];
    dds_sample_info_t info[64];
    const dds_return_t n = dds_takecdr(r.handle(), data, 64, info, DDS_ANY_STATE);
    const long long now = dds::realtimeNs();
    for (dds_return_t i = 0; i < n; ++i) {
      const std::uint32_t size = ddsi_serdata_size(data[i]);
      intent_dds_Belief sample{};
      if (info[i].valid_data && ddsi_serdata_to_sample(data[i], &sample, nullptr, nullptr)) {
        auto& s = per_camera[sample.camera];
        s.bytes += size;
        if (sample.sent_ns > 0) s.latency_ms.push_back(static_cast<double>(now - sample.sent_ns) / 1e6);
        dds_sample_free(&sample, &intent_dds_Belief_desc, DDS_FREE_CONTENTS);
      }
      ddsi_serdata_unref(data[i]);
    }
    std::this_thread::sleep_for(std::chrono::microseconds(500));
  }
  std::printf("{\"cameras\":[");
  bool first = true;
  for (const auto& [camera, s] : per_camera) {
    const double n = static_cast<double>(s.latency_ms.size());
    std::printf(
        "%s{\"camera\":\"%s\",\"beliefs\":%zu,\"latency_p50_ms\":%.3f,\"latency_p99_ms\":%.3f,"
        "\"cdr_bytes_per_belief\":%.1f,\"cdr_bytes_per_s\":%.1f}",
        first ? "" : ",", camera.c_str(), s.latency_ms.size(), percentile(s.latency_ms, 0.5),
        percentile(s.latency_ms, 0.99), n > 0 ? static_cast<double>(s.bytes) / n : 0.0,
        static_cast<double>(s.bytes) / seconds);
    first = false;
  }
  std::printf("]}\n");
  return 0;
}

int commands(const dds::Entity& p, const std::string& robot, double seconds) {
  dds::Reader<geometry_msgs_msg_dds__Twist_> r(p, &geometry_msgs_msg_dds__Twist__desc, "rt/" + robot + "/cmd_vel",
                                               dds::QosKind::kCommands);
  std::vector<double> latency_ms;
  const auto start = Clock::now();
  while (std::chrono::duration<double>(Clock::now() - start).count() < seconds) {
    r.take([&](const geometry_msgs_msg_dds__Twist_&, std::int64_t source_ns) {
      latency_ms.push_back(static_cast<double>(dds::realtimeNs() - source_ns) / 1e6);
    });
    std::this_thread::sleep_for(std::chrono::microseconds(500));
  }
  std::printf("{\"robot\":\"%s\",\"commands\":%zu,\"rate_hz\":%.2f,\"latency_p50_ms\":%.3f,\"latency_p99_ms\":%.3f}\n",
              robot.c_str(), latency_ms.size(), static_cast<double>(latency_ms.size()) / seconds,
              percentile(latency_ms, 0.5), percentile(latency_ms, 0.99));
  return 0;
}

int drive(const dds::Entity& p, const std::string& robot, double seconds) {
  dds::Writer<geometry_msgs_msg_dds__Twist_> w(p, &geometry_msgs_msg_dds__Twist__desc, "rt/" + robot + "/cmd_vel",
                                               dds::QosKind::kCommands);
  geometry_msgs_msg_dds__Twist_ twist{};
  twist.linear.x = 0.5;
  std::uint64_t sent = 0;
  std::uint32_t matched = 0;
  const auto start = Clock::now();
  while (std::chrono::duration<double>(Clock::now() - start).count() < seconds) {
    matched = std::max(matched, w.matched());
    sent += w.write(twist) ? 1 : 0;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  std::printf("{\"robot\":\"%s\",\"sent\":%llu,\"matched_max\":%u}\n", robot.c_str(),
              static_cast<unsigned long long>(sent), matched);
  return 0;
}

int runMode(const std::string& mode, const dds::Entity& p, int argc, char** argv) {
  const double seconds = std::atof(arg(argc, argv, "--seconds", "5").c_str());
  const std::string camera = arg(argc, argv, "--camera", "view-001");
  if (mode == "hostile")
    return hostile(p, camera, partitionOr(argc, argv, dds::beliefPartition(camera)), arg(argc, argv, "--kind", "nan"),
                   std::atoi(arg(argc, argv, "--count", "20").c_str()));
  if (mode == "flood")
    return flood(p, camera, partitionOr(argc, argv, ""), std::atof(arg(argc, argv, "--rate", "100").c_str()), seconds,
                 std::atoi(arg(argc, argv, "--components", "5").c_str()),
                 std::atoi(arg(argc, argv, "--cameras", "1").c_str()));
  if (mode == "beliefs") return beliefs(p, partitionOr(argc, argv, dds::kAllBeliefPartitions), seconds);
  if (mode == "commands") return commands(p, arg(argc, argv, "--robot", "youbot"), seconds);
  if (mode == "drive") return drive(p, arg(argc, argv, "--robot", "youbot"), seconds);
  std::fprintf(stderr, "intent-dds-probe: unknown mode %s\n", mode.c_str());
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: intent-dds-probe hostile|flood|beliefs|commands ...\n");
    return 2;
  }
  const std::string mode = argv[1];
  dds::Entity p;
  try {
    p = dds::createParticipant(arg(argc, argv, "--dds-enclave"));
  } catch (const dds::DdsError& e) {
    std::fprintf(stderr, "intent-dds-probe: %s\n", e.what());
    return 1;
  }
  try {
    return runMode(mode, p, argc, argv);
  } catch (const dds::DdsError& e) {  // a reader or writer DDS Security does not permit
    std::string reason = e.what();
    for (char& c : reason)
      if (c == '"' || c == '\\') c = '\'';
    std::printf("{\"refused\":\"%s\"}\n", reason.c_str());
    return 3;
  }
}
