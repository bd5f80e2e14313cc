#pragma once
// People and intents on ROS 2 topics, over the robots' DDS domain (CYCLONEDDS_URI):
//
//   rt/intent/people        intent_msgs/msg/People     every tracked person: id, track id,
//                                                     position, velocity, position covariance
//   rt/intent/intents       intent_msgs/msg/Intents    every agent: goal posterior, most likely
//                                                     goal, expected time, predicted path
//   rt/intent/people_poses  geometry_msgs/msg/PoseArray  the people as poses (heading along
//                                                     their velocity), for tools that know only
//                                                     the standard types
//
// Each message carries a std_msgs/Header: stamp = the snapshot's site time, frame_id "world"
// (the recording's frame). Types: schemas/idl/intent_msgs.idl, ros2_geometry.idl; the ROS 2
// package with the .msg forms is schemas/ros2/intent_msgs. QoS: ROS 2's default profile
// (reliable, keep last 10, volatile; dds_entity.h's kCommands), which every ROS 2 subscription
// matches, reliable or best effort.
//
// The pipeline thread offers snapshots (one slot, the newest replaces an unsent one); the
// publisher's thread converts and writes, so DDS never holds the pipeline up.

#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <thread>

#include "intent/dds/dds_entity.h"
#include "intent/observability/log.h"
#include "intent_msgs.h"  // idlc-generated
#include "ros2_geometry.h"
#include "snapshot/snapshot.h"

namespace intent::server {

inline constexpr const char* kPeopleTopic = "rt/intent/people";
inline constexpr const char* kIntentsTopic = "rt/intent/intents";
inline constexpr const char* kPeoplePosesTopic = "rt/intent/people_poses";
inline constexpr const char* kRosFrame = "world";

class PeoplePublisher {
 public:
  // Creates its writers on participant (the DDS bridge's: one participant per process, which
  // keeps discovery small); throws dds::DdsError when DDS refuses them.
  PeoplePublisher(const dds::Entity& participant, observability::Log& log);
  ~PeoplePublisher();  // stop()
  PeoplePublisher(const PeoplePublisher&) = delete;
  PeoplePublisher& operator=(const PeoplePublisher&) = delete;

  void start();
  void stop();                              // idempotent; joins the thread
  void offer(const SnapshotPtr& snapshot);  // any thread; never blocks on DDS

  std::uint64_t published() const;  // snapshots written (all three topics)
  std::uint64_t replaced() const;   // snapshots replaced before they were written

 private:
  void run();
  void publish(const Snapshot& s);

  observability::Log& log_;
  dds::Writer<intent_msgs_msg_dds__People_> people_;
  dds::Writer<intent_msgs_msg_dds__Intents_> intents_;
  dds::Writer<geometry_msgs_msg_dds__PoseArray_> poses_;

  mutable std::mutex mutex_;
  std::condition_variable wake_;
  SnapshotPtr pending_;
  bool running_ = false, stopping_ = false;
  std::uint64_t published_ = 0, replaced_ = 0;
  std::thread thread_;
};

}  // namespace intent::server
