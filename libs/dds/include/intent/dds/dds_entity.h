#pragma once
// Thin RAII over Cyclone DDS's C API: a participant, topics, readers and writers, each deleted
// with its owner. Typed Reader/Writer take the idlc-generated C struct and its descriptor.
// QoS is chosen per kind of data, in one place (qosFor), so every process agrees on it:
//
//   kBeliefs   best effort, keep last 1 per camera (the key), volatile. A belief is superseded
//              by the next frame's; resending a stale one would only delay fusion, and a lost
//              one costs nothing (fusion never waits for a camera).
//   kCommands  reliable, keep last 10, volatile: ROS 2's default profile, which a ROS 2 robot's
//              cmd_vel subscription uses, so the two match. Reliable because a lost stop must
//              be resent; bounded history so a slow robot never queues old commands.
//   kPoses     reliable, keep last 1. The reader is volatile so that it matches both our
//              simulator and ROS 2 amcl (whose amcl_pose is transient-local).
//   kServers   reliable, keep last 1, EXCLUSIVE ownership, liveliness MANUAL_BY_TOPIC with a
//              0.3 s lease: the servers' heartbeats (failover.h). A reader takes only the
//              strongest live writer's; a writer that stops (killed) loses the instance after the
//              lease, and the next strongest owns it.
//   kPlans     reliable, keep last 1 per robot, transient-local: the driving server's robot
//              plans, also for a standby that joins later.
//
// A writer or reader may be put in one DDS partition (its own publisher or subscriber): each
// camera's beliefs are in the camera's own (belief_partition.h), which DDS Security's
// permissions can bind to the camera's identity. "" is the default partition.
//
// Errors are DdsError (the call and Cyclone's return code), never an exit.

#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <dds/dds.h>

namespace intent::dds {

class DdsError : public std::runtime_error {
 public:
  DdsError(const std::string& call, dds_return_t code);

 protected:
  explicit DdsError(const std::string& message) : std::runtime_error(message) {}
};

enum class QosKind { kBeliefs, kCommands, kPoses, kServers, kPlans };

// The heartbeats' liveliness lease: how long a killed server keeps the site (docs/dds.md).
inline constexpr double kServerLeaseS = 0.3;

// A DDS entity handle that deletes the entity (and its children) when destroyed. Move-only.
class Entity {
 public:
  Entity() = default;
  explicit Entity(dds_entity_t handle) : handle_(handle) {}
  ~Entity() { reset(); }
  Entity(Entity&& other) noexcept : handle_(std::exchange(other.handle_, 0)) {}
  Entity& operator=(Entity&& other) noexcept {
    if (this != &other) {
      reset();
      handle_ = std::exchange(other.handle_, 0);
    }
    return *this;
  }
  Entity(const Entity&) = delete;
  Entity& operator=(const Entity&) = delete;

  dds_entity_t get() const { return handle_; }
  explicit operator bool() const { return handle_ > 0; }
  void reset();

 private:
  dds_entity_t handle_ = 0;
};

// The domain's participant (domain id from CYCLONEDDS_URI, default 0). Throws DdsError.
// enclave_dir: empty for a participant without DDS Security; otherwise the SROS2 enclave whose
// files authenticate it and say what it may publish and subscribe (dds_security.h). Its files
// are checked first: DdsSecurityError names a missing, unsigned or tampered file.
Entity createParticipant(const std::string& enclave_dir = "");
Entity createTopic(const Entity& participant, const dds_topic_descriptor_t* type, const std::string& name,
                   QosKind kind);

// How many remote endpoints currently match (publications for a reader, subscriptions for a writer).
std::uint32_t matchedCount(const Entity& endpoint, bool reader);

template <class T>
class Writer {
 public:
  Writer() = default;
  // ownership_strength: for an EXCLUSIVE kind (kServers), this writer's strength.
  // partition: the one partition it writes in, "" for the default.
  Writer(const Entity& participant, const dds_topic_descriptor_t* type, const std::string& topic, QosKind kind,
         std::int32_t ownership_strength = 0, const std::string& partition = "");
  // false (nothing sent) when Cyclone refuses the sample.
  bool write(const T& sample) const { return dds_write(writer_.get(), &sample) >= 0; }
  std::uint32_t matched() const { return matchedCount(writer_, false); }
  explicit operator bool() const { return static_cast<bool>(writer_); }

 private:
  Entity topic_;
  Entity publisher_;  // only with a partition
  Entity writer_;
};

template <class T>
class Reader {
 public:
  static constexpr std::size_t kMaxBatch = 64;  // samples taken per call: bounded work per poll

  Reader() = default;
  // partition: the one partition it reads (a DDS pattern: '*' and '?' match), "" for the default.
  Reader(const Entity& participant, const dds_topic_descriptor_t* type, const std::string& topic, QosKind kind,
         const std::string& partition = "");
  // Takes what has arrived (at most kMaxBatch samples) and calls fn(sample, source_timestamp_ns)
  // for each valid one; the samples are Cyclone's loans, valid only during the call. Returns the
  // number of samples taken.
  std::size_t take(const std::function<void(const T&, std::int64_t)>& fn) const;
  std::uint32_t matched() const { return matchedCount(reader_, true); }
  dds_entity_t handle() const { return reader_.get(); }

 private:
  Entity topic_;
  Entity subscriber_;  // only with a partition
  Entity reader_;
};

namespace detail {
Entity createWriter(const Entity& participant, const Entity& topic, QosKind kind, std::int32_t ownership_strength);
Entity createReader(const Entity& participant, const Entity& topic, QosKind kind);
// A publisher (or subscriber) in that one partition; an empty Entity for "" (the participant's own).
Entity createGroup(const Entity& participant, const std::string& partition, bool subscriber);
}  // namespace detail

template <class T>
Writer<T>::Writer(const Entity& participant, const dds_topic_descriptor_t* type, const std::string& topic, QosKind kind,
                  std::int32_t ownership_strength, const std::string& partition)
    : topic_(createTopic(participant, type, topic, kind)),
      publisher_(detail::createGroup(participant, partition, false)),
      writer_(detail::createWriter(publisher_ ? publisher_ : participant, topic_, kind, ownership_strength)) {}

template <class T>
Reader<T>::Reader(const Entity& participant, const dds_topic_descriptor_t* type, const std::string& topic, QosKind kind,
                  const std::string& partition)
    : topic_(createTopic(participant, type, topic, kind)),
      subscriber_(detail::createGroup(participant, partition, true)),
      reader_(detail::createReader(subscriber_ ? subscriber_ : participant, topic_, kind)) {}

template <class T>
std::size_t Reader<T>::take(const std::function<void(const T&, std::int64_t)>& fn) const {
  void* samples[kMaxBatch] = {};
  dds_sample_info_t infos[kMaxBatch];
  const dds_return_t n = dds_take(reader_.get(), samples, infos, kMaxBatch, kMaxBatch);
  if (n <= 0) return 0;
  for (dds_return_t i = 0; i < n; ++i)
    if (infos[i].valid_data) fn(*static_cast<const T*>(samples[i]), infos[i].source_timestamp);
  dds_return_loan(reader_.get(), samples, n);
  return static_cast<std::size_t>(n);
}

}  // namespace intent::dds
