// The DDS facts the hot standby rests on (docs/dds.md, Hot standby), with real Cyclone entities:
// an exclusive writer never reaches a shared reader (so rt/<robot>/cmd_vel, which a ROS 2 robot
// reads SHARED, cannot carry the failover), and on intent/servers a reader takes only the
// strongest live writer's heartbeats, the next one's once that writer is gone.

#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>
#include <thread>

#include "dds_participant_test.h"
#include "intent/dds/bounded_string.h"
#include "intent/dds/dds_entity.h"
#include "ros2_geometry.h"
#include "standby.h"

namespace {

using namespace intent;

class DdsOwnership : public dds_test::ParticipantTest {};

TEST_F(DdsOwnership, ExclusiveWriterDoesNotReachASharedReader) {
  // The robot's side: our cmd_vel reader QoS, which is ROS 2's (no ownership policy: SHARED).
  dds::Reader<geometry_msgs_msg_dds__Twist_> robot(participant_, &geometry_msgs_msg_dds__Twist__desc,
                                                   "rt/owntest/cmd_vel", dds::QosKind::kCommands);
  const dds::Entity topic = dds::createTopic(participant_, &geometry_msgs_msg_dds__Twist__desc, "rt/owntest/cmd_vel",
                                             dds::QosKind::kCommands);
  dds_qos_t* qos = dds_create_qos();
  dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_MSECS(100));
  dds_qset_ownership(qos, DDS_OWNERSHIP_EXCLUSIVE);
  dds_qset_ownership_strength(qos, 100);
  const dds::Entity writer(dds_create_writer(participant_.get(), topic.get(), qos, nullptr));
  dds_delete_qos(qos);
  ASSERT_TRUE(writer);
  // Local endpoints are matched (or refused) when created: the refusal is already recorded.
  dds_requested_incompatible_qos_status_t refused{};
  for (int i = 0; i < 100 && refused.total_count == 0; ++i) {
    ASSERT_EQ(dds_get_requested_incompatible_qos_status(robot.handle(), &refused), 0);
    if (refused.total_count == 0) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  EXPECT_GE(refused.total_count, 1u);
  EXPECT_EQ(refused.last_policy_id, static_cast<std::uint32_t>(DDS_OWNERSHIP_QOS_POLICY_ID));
  EXPECT_EQ(robot.matched(), 0u);
  geometry_msgs_msg_dds__Twist_ t{};
  t.linear.x = 0.5;
  dds_write(writer.get(), &t);
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  EXPECT_EQ(robot.take([](const geometry_msgs_msg_dds__Twist_&, std::int64_t) {}), 0u);
}

TEST_F(DdsOwnership, HeartbeatsOfTheStrongestLiveServerOnly) {
  dds::Reader<intent_dds_ServerHeartbeat> reader(participant_, &intent_dds_ServerHeartbeat_desc, "intent/servers",
                                                 dds::QosKind::kServers);
  auto primary = std::make_unique<dds::Writer<intent_dds_ServerHeartbeat>>(
      participant_, &intent_dds_ServerHeartbeat_desc, "intent/servers", dds::QosKind::kServers, 100);
  dds::Writer<intent_dds_ServerHeartbeat> standby(participant_, &intent_dds_ServerHeartbeat_desc, "intent/servers",
                                                  dds::QosKind::kServers, 50);
  const auto beat = [](const dds::Writer<intent_dds_ServerHeartbeat>& w, const char* name) {
    intent_dds_ServerHeartbeat hb{};
    std::strcpy(hb.site, "owntest");
    std::strcpy(hb.server, name);
    w.write(hb);
  };
  // This site's heartbeats only: an intentd another test runs on the domain beats for its own
  // site (another key, another owner), which is how Failover reads them too.
  const auto owners = [&] {
    std::string seen;
    reader.take([&](const intent_dds_ServerHeartbeat& m, std::int64_t) {
      if (dds::fromBounded(m.site) == "owntest") seen += dds::fromBounded(m.server) + " ";
    });
    return seen;
  };
  beat(*primary, "primary");
  beat(standby, "standby");
  beat(*primary, "primary");
  beat(standby, "standby");
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  EXPECT_EQ(owners(), "primary ");  // keep last 1, and the standby's samples are not the owner's
  primary.reset();                  // the primary gone (a kill: its lease runs out instead)
  beat(standby, "standby");
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  EXPECT_EQ(owners(), "standby ");
}

}  // namespace
