// Robot commands in a recording (/intent/commands and the /robots/commands arrows): the demo
// world's robots' commands come with their tick, a DDS bridge's from its own thread at the same
// time; every one is in the file (or counted as dropped), the file's log times never go back,
// and each message reads back as what was sent.
#include <gtest/gtest.h>

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "intent/mcap/mcap_reader.h"
#include "intent/observability/log.h"
#include "pipeline/pipeline.h"
#include "recording/recorder.h"
#include "recording/session_record.h"
#include "site/site_config.h"

namespace intent::server {
namespace {

using nlohmann::json;

std::string tempFile(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("intent_" + name + "_" + std::to_string(::getpid()) + ".mcap"))
      .string();
}

RobotCommand ddsCommand(int i) {
  return {"yb", "dds", 0.1 * i, Vec2{1.0, 2.0 + 0.001 * i}, Vec2{0.3, -0.1}, "single", Vec2{3.0, 1.5}};
}

std::size_t count(const recording::McapContents& c, const char* topic) {
  const auto* ch = c.channel(topic);
  if (!ch) return 0;
  std::size_t n = 0;
  for (const auto& m : c.messages) n += m.channel_id == ch->id ? 1 : 0;
  return n;
}

TEST(RecorderCommands, TheDemoRobotsCommandsComeWithEachLiveTick) {
  Pipeline p(parseSite(demoSiteDocument()));
  for (int i = 0; i < 30; ++i) {
    p.tick();
    ASSERT_EQ(p.lastCommands().size(), 1u) << "one simulated robot, one command a tick";
    const RobotCommand& c = p.lastCommands()[0];
    EXPECT_EQ(c.robot, "youbot-1");
    EXPECT_EQ(c.source, "simulated");
    EXPECT_EQ(c.stamp_s, p.lastInputs().stamp_s);
    EXPECT_EQ(c.plan, "cycle");
    ASSERT_TRUE(c.goal && c.position);
  }
  // Commanded velocities move the robot: after a second it is going somewhere.
  EXPECT_GT(norm(p.lastCommands()[0].velocity), 0.05);
  // A reprocess has no demo world: no commands (and nothing left over from a live tick).
  Pipeline again(parseSite(demoSiteDocument()));
  again.tick();
  ASSERT_FALSE(again.lastCommands().empty()) << "a live tick commands the demo robot";
  again.tick(p.lastInputs());
  EXPECT_TRUE(again.lastCommands().empty());
}

TEST(RecorderCommands, CommandsFromTicksAndAnotherThreadAreAllRecordedInTimeOrder) {
  const std::string file = tempFile("commands");
  observability::Log log(observability::LogLevel::kWarn);
  Pipeline p(parseSite(demoSiteDocument()));
  std::size_t demo_commands = 0;
  constexpr int kBridgeCommands = 400;
  {
    recording::Recorder recorder({file}, p.site(), log);
    std::atomic<bool> go{false};
    std::thread bridge([&] {  // as the DDS bridge: its own thread, its own rate
      while (!go.load()) std::this_thread::yield();
      for (int i = 0; i < kBridgeCommands; ++i) {
        recorder.onCommand(ddsCommand(i));
        if (i % 8 == 0) std::this_thread::sleep_for(std::chrono::microseconds(200));
      }
    });
    go = true;
    for (int i = 0; i < 90; ++i) {
      const auto s = p.tick();
      recorder.onTick(p.lastInputs(), s, p.lastImages(), p.lastCommands());
      demo_commands += p.lastCommands().size();
    }
    bridge.join();
    recorder.stop();
    EXPECT_EQ(recorder.droppedCommands(), 0u);
    EXPECT_FALSE(recorder.failed());
  }
  const auto c = recording::readMcap(file);
  EXPECT_TRUE(c.has_summary);
  EXPECT_EQ(count(c, recording::kCommandsTopic), demo_commands + kBridgeCommands);
  EXPECT_EQ(count(c, "/robots/commands"), demo_commands + kBridgeCommands) << "an arrow per command";
  std::uint64_t last = 0;
  for (const auto& m : c.messages) {
    EXPECT_GE(m.log_time_ns, last) << "log times never go back in the file";
    last = m.log_time_ns;
  }
  // Read back as sent, in the bridge's order.
  const auto* ch = c.channel(recording::kCommandsTopic);
  ASSERT_TRUE(ch);
  int next_dds = 0;
  std::size_t simulated = 0;
  for (const auto& m : c.messages) {
    if (m.channel_id != ch->id) continue;
    const RobotCommand r = recording::commandFromJson(json::parse(m.data.begin(), m.data.end()));
    if (r.source == "simulated") {
      ++simulated;
      EXPECT_EQ(r.robot, "youbot-1");
      EXPECT_EQ(static_cast<double>(m.log_time_ns), std::round(r.stamp_s * 1e9)) << "a tick's command at its tick";
      continue;
    }
    const RobotCommand sent = ddsCommand(next_dds++);
    EXPECT_EQ(r.robot, sent.robot);
    EXPECT_EQ(r.stamp_s, sent.stamp_s);
    EXPECT_EQ(r.position->y, sent.position->y);
    EXPECT_EQ(r.velocity.x, sent.velocity.x);
    EXPECT_EQ(r.plan, "single");
    EXPECT_EQ(r.goal->x, 3.0);
  }
  EXPECT_EQ(next_dds, kBridgeCommands);
  EXPECT_EQ(simulated, demo_commands);
  std::filesystem::remove(file);
}

TEST(RecorderCommands, ACommandFloodIsBoundedAndCounted) {
  const std::string file = tempFile("flood");
  observability::Log log(observability::LogLevel::kError);
  Pipeline p(parseSite(demoSiteDocument()));
  recording::RecorderParams params{file};
  params.max_queued_commands = 4;
  constexpr int kSent = 5000;
  std::uint64_t dropped = 0;
  {
    recording::Recorder recorder(params, p.site(), log);
    for (int i = 0; i < kSent; ++i) recorder.onCommand(ddsCommand(i));  // faster than any disk
    recorder.stop();
    dropped = recorder.droppedCommands();
  }
  const auto c = recording::readMcap(file);
  EXPECT_GT(dropped, 0u) << "4 queued at most: some must have been dropped";
  EXPECT_EQ(count(c, recording::kCommandsTopic) + dropped, static_cast<std::size_t>(kSent));
  std::filesystem::remove(file);
}

TEST(RecorderCommands, NoPoseAndNoGoalAreNull) {
  RobotCommand c{"yb", "dds", 1.5, std::nullopt, {}, "stop", std::nullopt};
  const json j = recording::commandJson(c);
  EXPECT_TRUE(j["position"].is_null());
  EXPECT_TRUE(j["goal"].is_null());
  const RobotCommand back = recording::commandFromJson(json::parse(j.dump()));
  EXPECT_FALSE(back.position);
  EXPECT_FALSE(back.goal);
  EXPECT_EQ(back.plan, "stop");
}

}  // namespace
}  // namespace intent::server
