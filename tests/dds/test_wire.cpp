// The bytes on the wire. A real ROS 2 robot (rmw_cyclonedds) decodes our cmd_vel and we decode
// its amcl_pose, so the layout must be ROS 2's to the byte: these tests pin it, in memory (the
// C structs idlc generates) and as serialised by Cyclone itself after a loopback round trip.

#include <gtest/gtest.h>

#include <chrono>
#include <cstddef>
#include <cstdlib>
#include <cstring>
#include <thread>
#include <vector>

#include <dds/ddsi/ddsi_serdata.h>

#include "belief.h"
#include "dds_participant_test.h"
#include "intent/dds/belief_codec.h"
#include "intent/dds/dds_entity.h"
#include "ros2_geometry.h"

namespace {

using namespace intent;

TEST(DdsWire, TwistStructMatchesRos2) {
  EXPECT_STREQ(geometry_msgs_msg_dds__Twist__desc.m_typename, "geometry_msgs::msg::dds_::Twist_");
  EXPECT_STREQ(geometry_msgs_msg_dds__PoseWithCovarianceStamped__desc.m_typename,
               "geometry_msgs::msg::dds_::PoseWithCovarianceStamped_");
  EXPECT_EQ(sizeof(geometry_msgs_msg_dds__Vector3_), 24u);
  EXPECT_EQ(sizeof(geometry_msgs_msg_dds__Twist_), 48u);
  EXPECT_EQ(offsetof(geometry_msgs_msg_dds__Twist_, linear), 0u);
  EXPECT_EQ(offsetof(geometry_msgs_msg_dds__Twist_, angular), 24u);
  EXPECT_EQ(offsetof(geometry_msgs_msg_dds__Vector3_, y), 8u);
  EXPECT_EQ(offsetof(geometry_msgs_msg_dds__Vector3_, z), 16u);
  EXPECT_EQ(sizeof(geometry_msgs_msg_dds__PoseWithCovariance_), (3 + 4 + 36) * sizeof(double));
}

// Waits for a sample on `reader` as serialised CDR (encapsulation header included).
std::vector<unsigned char> takeCdr(dds_entity_t reader) {
  for (int attempt = 0; attempt < 300; ++attempt) {
    ddsi_serdata* data = nullptr;
    dds_sample_info_t info;
    if (dds_takecdr(reader, &data, 1, &info, DDS_ANY_STATE) == 1) {
      std::vector<unsigned char> bytes(ddsi_serdata_size(data));
      ddsi_serdata_to_ser(data, 0, bytes.size(), bytes.data());
      ddsi_serdata_unref(data);
      return bytes;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return {};
}

class DdsLoopback : public dds_test::ParticipantTest {};

TEST_F(DdsLoopback, TwistCdrBytesAreRos2s) {
  dds::Writer<geometry_msgs_msg_dds__Twist_> writer(participant_, &geometry_msgs_msg_dds__Twist__desc,
                                                    "rt/wiretest/cmd_vel", dds::QosKind::kCommands);
  dds::Reader<geometry_msgs_msg_dds__Twist_> reader(participant_, &geometry_msgs_msg_dds__Twist__desc,
                                                    "rt/wiretest/cmd_vel", dds::QosKind::kCommands);
  geometry_msgs_msg_dds__Twist_ t{{0.5, -0.25, 0.0}, {0.0, 0.0, 1.5}};
  ASSERT_TRUE(writer.write(t));
  const auto bytes = takeCdr(reader.handle());
  ASSERT_EQ(bytes.size(), 4u + 48u);  // encapsulation header, six doubles, no padding
  // CDR_LE (0x0001), options 0: what rmw_cyclonedds sends on x86.
  EXPECT_EQ(bytes[0], 0x00);
  EXPECT_EQ(bytes[1], 0x01);
  EXPECT_EQ(bytes[2], 0x00);
  EXPECT_EQ(bytes[3], 0x00);
  const double expected[6] = {0.5, -0.25, 0.0, 0.0, 0.0, 1.5};
  for (int i = 0; i < 6; ++i) {
    double v;
    std::memcpy(&v, bytes.data() + 4 + 8 * i, 8);
    EXPECT_EQ(v, expected[i]) << "double " << i;
  }
}

TEST_F(DdsLoopback, PoseCdrLayoutIsRos2s) {
  dds::Writer<geometry_msgs_msg_dds__PoseWithCovarianceStamped_> writer(
      participant_, &geometry_msgs_msg_dds__PoseWithCovarianceStamped__desc, "rt/wiretest/amcl_pose",
      dds::QosKind::kPoses);
  dds::Reader<geometry_msgs_msg_dds__PoseWithCovarianceStamped_> reader(
      participant_, &geometry_msgs_msg_dds__PoseWithCovarianceStamped__desc, "rt/wiretest/amcl_pose",
      dds::QosKind::kPoses);
  geometry_msgs_msg_dds__PoseWithCovarianceStamped_ p{};
  p.header.stamp.sec = 7;
  p.header.stamp.nanosec = 500;
  char frame[] = "map";
  p.header.frame_id = frame;
  p.pose.pose.position.x = 1.25;
  p.pose.pose.orientation.w = 1.0;
  p.pose.covariance[35] = 0.5;
  ASSERT_TRUE(writer.write(p));
  const auto b = takeCdr(reader.handle());
  // header(4) + sec(4) nanosec(4) + string length(4) "map\0"(4) = 20, already 8-aligned after the
  // encapsulation header's 4 (CDR aligns relative to the payload: 16 -> doubles at payload 16),
  // then 7 doubles of pose and 36 of covariance.
  ASSERT_EQ(b.size(), 4u + 16u + 7 * 8u + 36 * 8u);
  std::int32_t sec;
  std::uint32_t len;
  std::memcpy(&sec, b.data() + 4, 4);
  std::memcpy(&len, b.data() + 12, 4);
  EXPECT_EQ(sec, 7);
  EXPECT_EQ(len, 4u);
  EXPECT_EQ(std::memcmp(b.data() + 16, "map", 4), 0);
  double x, w, last;
  std::memcpy(&x, b.data() + 20, 8);
  std::memcpy(&w, b.data() + 20 + 6 * 8, 8);
  std::memcpy(&last, b.data() + b.size() - 8, 8);
  EXPECT_EQ(x, 1.25);
  EXPECT_EQ(w, 1.0);
  EXPECT_EQ(last, 0.5);
}

TEST_F(DdsLoopback, BeliefRoundTrip) {
  dds::Writer<intent_dds_Belief> writer(participant_, &intent_dds_Belief_desc, "intent/wiretest_beliefs",
                                        dds::QosKind::kBeliefs);
  dds::Reader<intent_dds_Belief> reader(participant_, &intent_dds_Belief_desc, "intent/wiretest_beliefs",
                                        dds::QosKind::kBeliefs);
  tracking::Belief b;
  b.stamp_s = 3.5;
  tracking::BeliefComponent c;
  c.gaussian = {0.5, {1.0, 2.0}, {0.04, 0.01, 0.09}};
  c.velocity_mps = {0.3, -0.1};
  b.components = {c, c};
  std::vector<intent_dds_BeliefComponent> storage;
  const auto wire = dds::toWire(b, "cam-1", 42, 0, storage);
  // Best effort: the reader may match after the first write, so write until one arrives.
  tracking::Belief got;
  std::size_t taken = 0;
  for (int attempt = 0; attempt < 300 && taken == 0; ++attempt) {
    writer.write(wire);
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    taken = reader.take([&](const intent_dds_Belief& m, std::int64_t) {
      EXPECT_STREQ(m.camera, "cam-1");
      EXPECT_EQ(m.seq, 42u);
      EXPECT_EQ(dds::fromWire(m, {}, got), tracking::BeliefFault::kNone);
    });
  }
  ASSERT_GT(taken, 0u);
  ASSERT_EQ(got.components.size(), 2u);
  EXPECT_EQ(got.stamp_s, 3.5);
  EXPECT_EQ(got.components[1].gaussian.mean.y, 2.0);
  EXPECT_EQ(got.components[1].gaussian.covariance.xy, 0.01);
  EXPECT_EQ(got.components[1].velocity_mps.x, 0.3);
}

TEST(BeliefCodec, RefusesHostileMessages) {
  tracking::Belief b;
  tracking::BeliefComponent c;
  c.gaussian = {0.5, {1.0, 2.0}, {0.04, 0.0, 0.04}};
  b.components = {c};
  std::vector<intent_dds_BeliefComponent> storage;
  tracking::Belief out;
  auto fault = [&](auto mutate) {
    auto w = dds::toWire(b, "c", 1, 0, storage);
    mutate(w);
    return dds::fromWire(w, {}, out);
  };
  EXPECT_EQ(fault([](intent_dds_Belief&) {}), tracking::BeliefFault::kNone);
  EXPECT_EQ(fault([](intent_dds_Belief& w) { w.version = 99; }), tracking::BeliefFault::kVersion);
  EXPECT_EQ(fault([](intent_dds_Belief& w) { w.components._buffer[0].mean[0] = std::nan(""); }),
            tracking::BeliefFault::kNonFinite);
  EXPECT_EQ(fault([](intent_dds_Belief& w) { w.components._buffer[0].covariance[0] = 1e6; }),
            tracking::BeliefFault::kCovariance);
  EXPECT_EQ(fault([](intent_dds_Belief& w) { w.components._buffer[0].covariance[1] = 1.0; }),
            tracking::BeliefFault::kCovariance);  // not positive definite
  EXPECT_EQ(fault([](intent_dds_Belief& w) { w.components._length = 1000000; }),
            tracking::BeliefFault::kTooManyComponents);  // refused before reading the (short) buffer
  EXPECT_EQ(fault([](intent_dds_Belief& w) { w.stamp_s = INFINITY; }), tracking::BeliefFault::kNonFinite);
}

}  // namespace
