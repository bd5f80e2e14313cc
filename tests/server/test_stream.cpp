// WS /v1/stream against the real intentd: delivery, subscriptions, slow clients, many clients.

#include <atomic>
#include <cmath>
#include <thread>

#include <gtest/gtest.h>

#include "test_support.h"

namespace intent::test {
namespace {

using nlohmann::json;
using std::chrono::milliseconds;

json nextTick(client::WsClient& ws, milliseconds timeout = milliseconds(2000)) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < deadline) {
    const auto m = ws.read(timeout);
    if (!m) return nullptr;
    json j = json::parse(*m);
    if (j["type"] == "tick") return j;
  }
  return nullptr;
}

TEST(Stream, DeliversOneMessagePerInferenceTick) {
  ServerProcess server({"--port", "0"});
  client::WsClient ws(endpointOf(server));
  std::uint64_t last = 0;
  int received = 0;
  const auto start = std::chrono::steady_clock::now();
  while (received < 10) {
    const json m = nextTick(ws);
    ASSERT_FALSE(m.is_null()) << "no message";
    EXPECT_TRUE(m["agents"].is_array());
    EXPECT_TRUE(m["tracks"].is_array());
    EXPECT_GT(m["tick"].get<std::uint64_t>(), last);
    last = m["tick"].get<std::uint64_t>();
    ++received;
  }
  // 10 messages at 10 Hz: about a second (the first one comes at once).
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::milliseconds(2500));
}

TEST(Stream, SubscriptionSelectsAgentsFieldsAndRate) {
  ServerProcess server({"--port", "0"});
  client::WsClient ws(endpointOf(server));
  ws.write(R"({"agents":["youbot-1"],"fields":["position","most_likely_goal"],"rate_hz":2})");
  bool subscribed = false;
  for (int i = 0; i < 20 && !subscribed; ++i) {
    const auto m = ws.read(milliseconds(2000));
    ASSERT_TRUE(m);
    subscribed = json::parse(*m)["type"] == "subscribed";
  }
  ASSERT_TRUE(subscribed);
  const json first = nextTick(ws);
  const json second = nextTick(ws);
  ASSERT_FALSE(second.is_null());
  ASSERT_EQ(second["agents"].size(), 1u) << second;
  const json& robot = second["agents"][0];
  EXPECT_EQ(robot["id"], "youbot-1");
  EXPECT_TRUE(robot.contains("position"));
  EXPECT_TRUE(robot.contains("most_likely_goal"));
  EXPECT_FALSE(robot.contains("goals"));
  EXPECT_FALSE(second.contains("tracks"));
  // 2 Hz of a 10 Hz pipeline: consecutive messages are ticks >= 4 apart.
  EXPECT_GE(second["tick"].get<int>() - first["tick"].get<int>(), 4);
}

TEST(Stream, BadSubscriptionIsAnsweredNotFatal) {
  ServerProcess server({"--port", "0"});
  client::WsClient ws(endpointOf(server));
  ws.write("{not json");
  ws.write(R"({"fields":["colour"]})");
  int errors = 0;
  json with_path;
  for (int i = 0; i < 30 && errors < 2; ++i) {
    const auto m = ws.read(milliseconds(2000));
    ASSERT_TRUE(m);
    const json j = json::parse(*m);
    if (j["type"] == "error") {
      ++errors;
      if (!j["path"].is_null()) with_path = j;
    }
  }
  EXPECT_EQ(errors, 2);
  EXPECT_EQ(with_path["path"], "/fields/0");
  EXPECT_FALSE(nextTick(ws).is_null());  // still streaming
}

TEST(Stream, SlowClientGetsTheNewestAndDoesNotSlowOthers) {
  // 20 people and 2 robots: messages of several kilobytes, so a reader that stops reading
  // fills the kernel buffers within a second or two.
  ServerProcess server({"--site", sourceDir() + "/tests/server/sites/crowd.json", "--port", "0"});
  ASSERT_TRUE(waitUntil([&] { return json::parse(get(server, "/v1/agents").body)["agents"].size() >= 10; },
                        std::chrono::seconds(5)));
  client::WsClient slow(endpointOf(server), "/v1/stream", 4096);
  client::WsClient fast(endpointOf(server));
  // The fast client reads for 3 s while the slow one reads nothing.
  int fast_received = 0;
  std::uint64_t first_tick = 0, last_tick = 0;
  const auto start = std::chrono::steady_clock::now();
  while (std::chrono::steady_clock::now() - start < std::chrono::seconds(3)) {
    const json m = nextTick(fast);
    ASSERT_FALSE(m.is_null());
    if (!first_tick) first_tick = m["tick"];
    last_tick = m["tick"];
    ++fast_received;
  }
  const auto produced = last_tick - first_tick + 1;
  // Margins for a loaded machine: the point is that the fast client is not held to the slow one.
  EXPECT_GE(static_cast<double>(fast_received), 0.8 * static_cast<double>(produced));
  EXPECT_GE(fast_received, 20);

  // Now the slow client drains what is buffered: it must reach the current tick quickly and
  // must have skipped ticks (never a queue of everything it missed).
  std::uint64_t slow_received = 0, slow_last = 0;
  const auto drain_start = std::chrono::steady_clock::now();
  while (slow_last < last_tick && std::chrono::steady_clock::now() - drain_start < std::chrono::seconds(3)) {
    const json m = nextTick(slow);
    ASSERT_FALSE(m.is_null());
    slow_last = m["tick"];
    ++slow_received;
  }
  EXPECT_GE(slow_last, last_tick);
  EXPECT_LT(slow_received, slow_last - first_tick + 1) << "the slow client got every tick: nothing was skipped";
  const auto metrics = get(server, "/metrics").body;
  EXPECT_EQ(metrics.find("intent_stream_messages_replaced_total 0\n"), std::string::npos) << metrics;
}

TEST(Stream, TwentyFourClientsAllReceive) {
  ServerProcess server({"--port", "0"});
  std::vector<std::thread> threads;
  std::atomic<int> complete{0};
  for (int c = 0; c < 24; ++c)
    threads.emplace_back([&] {
      try {
        client::WsClient ws(endpointOf(server));
        int n = 0;
        while (n < 5 && !nextTick(ws).is_null()) ++n;
        if (n == 5) complete++;
      } catch (const std::exception&) {}
    });
  for (auto& t : threads) t.join();
  EXPECT_EQ(complete.load(), 24);
  const std::string metrics = get(server, "/metrics").body;
  EXPECT_NE(metrics.find("intent_stream_messages_sent_total"), std::string::npos);
  EXPECT_NE(metrics.find("intent_stream_latency_ms_bucket{le=\"+Inf\"}"), std::string::npos);
  EXPECT_EQ(metrics.find("intent_stream_latency_ms_count 0\n"), std::string::npos);
}

TEST(Stream, APostedFrameIsPublishedByATickOfItsOwn) {
  // The crowd site's "door" is an external camera. Each frame posted to it comes back in a
  // message whose cameras[] shows its stamp; an arrival tick runs at the site time of its
  // wall-clock instant, between the clock's ticks (k / 30 s), with the posteriors of the last
  // inference. A frame that lands just before a clock tick is taken by that tick instead, so of
  // five frames at least one must have had a tick of its own.
  ServerProcess server({"--site", sourceDir() + "/tests/server/sites/crowd.json", "--port", "0"},
                       {{"INTENT_TOKEN", kToken}});
  client::WsClient ws(endpointOf(server));
  ws.write(R"({"agents":["none"],"fields":["id"]})");  // small messages: cameras only
  int off_the_clock = 0;
  for (int i = 0; i < 5; ++i) {
    const double stamp = 500.0 + i;
    const auto r = send(server, "POST", "/v1/detections",
                        json{{"camera", "door"}, {"stamp", stamp}, {"points", {{6.0, 4.0}}}}.dump(), kToken);
    ASSERT_EQ(r.status, 202) << r.body;
    json carried;
    for (int m = 0; m < 100 && carried.is_null(); ++m) {
      const json tick = nextTick(ws);
      ASSERT_FALSE(tick.is_null()) << "no message carries frame " << i;
      for (const auto& c : tick["cameras"])
        if (c["id"] == "door" && c["last_stamp"] == stamp) carried = tick;
    }
    ASSERT_FALSE(carried.is_null()) << "frame " << i << " never shown";
    const double at = carried["stamp"].get<double>(), inferred = carried["inference_stamp"].get<double>();
    EXPECT_LE(inferred, at);
    const double clock_ticks = at * 30.0;
    if (std::abs(clock_ticks - std::round(clock_ticks)) * (1000.0 / 30.0) > 1.0) ++off_the_clock;  // > 1 ms off
    std::this_thread::sleep_for(std::chrono::milliseconds(37 * (i + 1) % 50));  // another phase of the clock
  }
  EXPECT_GE(off_the_clock, 1);
  const std::string metrics = get(server, "/metrics").body;
  EXPECT_EQ(metrics.find("intent_arrival_stream_latency_ms_count 0\n"), std::string::npos) << "measured";
}

TEST(Stream, UpgradeElsewhereIs404) {
  ServerProcess server({"--port", "0"});
  EXPECT_THROW(client::WsClient(endpointOf(server), "/v1/agents"), std::exception);
}

}  // namespace
}  // namespace intent::test
