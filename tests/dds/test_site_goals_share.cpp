// intent/site_goals (server/dds/site_goals_share.h) between two servers of a site, with real
// Cyclone entities: the driver's set reaches the other; its own, another site's, and anything
// that is not a goal set on the floor is never applied (the last counted).

#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <string>
#include <thread>
#include <vector>

#include <unistd.h>

#include "dds/site_goals_share.h"
#include "dds_participant_test.h"
#include "intent/dds/dds_entity.h"
#include "standby.h"

namespace {

using namespace intent;
using inference::Goal;

class SiteGoalsShareTest : public dds_test::ParticipantTest {
 protected:
  // A site name no other test process on this domain uses (the topic is transient-local).
  std::string site(const char* what) const { return std::string(what) + "-" + std::to_string(getpid()); }

  // Takes until something is applied or two seconds pass.
  static std::vector<std::vector<Goal>> takeFor(server::SiteGoalsShare& share, std::size_t want) {
    std::vector<std::vector<Goal>> got;
    const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(2);
    while (got.size() < want && std::chrono::steady_clock::now() < end) {
      share.take([&](std::vector<Goal> goals) { got.push_back(std::move(goals)); });
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return got;
  }

  const inference::Region floor_{{0, 0}, {8, 6}};
  const std::vector<Goal> goals_{{1, "door", {1, 1}, 0.6}, {7, "window", {7.5, 5.25}, 0.4}};
};

TEST_F(SiteGoalsShareTest, TheDriversSetReachesTheOtherServerAndNotItself) {
  server::SiteGoalsShare primary(participant_, site("share"), "host/1", floor_);
  server::SiteGoalsShare standby(participant_, site("share"), "host/2", floor_);
  ASSERT_TRUE(primary.publish(goals_));
  const auto got = takeFor(standby, 1);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_TRUE(server::sameGoals(got[0], goals_));
  EXPECT_TRUE(takeFor(primary, 1).empty());  // its own set is not taken back
  EXPECT_EQ(standby.rejected(), 0u);
}

TEST_F(SiteGoalsShareTest, AnotherSitesSetIsSkipped) {
  server::SiteGoalsShare other(participant_, site("other"), "host/1", floor_);
  server::SiteGoalsShare ours(participant_, site("ours"), "host/2", floor_);
  ASSERT_TRUE(other.publish(goals_));
  EXPECT_TRUE(takeFor(ours, 1).empty());
  EXPECT_EQ(ours.rejected(), 0u);  // someone else's business, not a fault
}

TEST_F(SiteGoalsShareTest, WhatIsNotAGoalSetOnTheFloorIsCountedAndNeverApplied) {
  const std::string name = site("bad");
  server::SiteGoalsShare standby(participant_, name, "host/2", floor_);
  dds::Writer<intent_dds_SiteGoals> foreign(participant_, &intent_dds_SiteGoals_desc, "intent/site_goals",
                                            dds::QosKind::kPlans);
  const char* documents[] = {
      "not json",
      R"({"goals": []})",                                                              // none
      R"({"goals": [{"id": 1, "position": [20, 1]}]})",                                // off the floor
      R"({"goals": [{"id": 1, "position": [1, 1]}, {"id": 1, "position": [2, 2]}]})",  // duplicate id
      R"({"other": 1})",
  };
  std::uint64_t seq = 0;
  for (const char* doc : documents) {
    intent_dds_SiteGoals m{};
    std::strncpy(m.site, name.c_str(), sizeof m.site - 1);
    std::strncpy(m.server, "host/9", sizeof m.server - 1);
    std::string text = doc;
    m.goals_json = text.data();
    m.seq = ++seq;
    ASSERT_TRUE(foreign.write(m));
    // keep last 1 per site: one at a time, each taken before the next is written
    const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(2);
    while (standby.rejected() < seq && std::chrono::steady_clock::now() < end) {
      standby.take([](std::vector<Goal>) { ADD_FAILURE() << "a bad goal set was applied"; });
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    EXPECT_EQ(standby.rejected(), seq) << doc;
  }
}

}  // namespace
