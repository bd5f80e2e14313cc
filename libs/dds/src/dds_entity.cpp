#include "intent/dds/dds_entity.h"

#include "intent/dds/dds_security.h"

namespace intent::dds {

namespace {

// Owns a dds_qos_t for the duration of one create call.
struct Qos {
  dds_qos_t* q = dds_create_qos();
  ~Qos() { dds_delete_qos(q); }
  Qos() = default;
  Qos(const Qos&) = delete;
  Qos& operator=(const Qos&) = delete;
};

void apply(dds_qos_t* q, QosKind kind, bool reader) {
  switch (kind) {
    case QosKind::kBeliefs:
      dds_qset_reliability(q, DDS_RELIABILITY_BEST_EFFORT, 0);
      dds_qset_history(q, DDS_HISTORY_KEEP_LAST, 1);
      dds_qset_durability(q, DDS_DURABILITY_VOLATILE);
      break;
    case QosKind::kCommands:
      dds_qset_reliability(q, DDS_RELIABILITY_RELIABLE, DDS_MSECS(100));
      dds_qset_history(q, DDS_HISTORY_KEEP_LAST, 10);
      dds_qset_durability(q, DDS_DURABILITY_VOLATILE);
      break;
    case QosKind::kPoses:
      dds_qset_reliability(q, DDS_RELIABILITY_RELIABLE, DDS_MSECS(100));
      dds_qset_history(q, DDS_HISTORY_KEEP_LAST, 1);
      dds_qset_durability(q, reader ? DDS_DURABILITY_VOLATILE : DDS_DURABILITY_TRANSIENT_LOCAL);
      break;
    case QosKind::kServers:
      dds_qset_reliability(q, DDS_RELIABILITY_RELIABLE, DDS_MSECS(100));
      dds_qset_history(q, DDS_HISTORY_KEEP_LAST, 1);
      dds_qset_durability(q, DDS_DURABILITY_VOLATILE);
      dds_qset_ownership(q, DDS_OWNERSHIP_EXCLUSIVE);
      dds_qset_liveliness(q, DDS_LIVELINESS_MANUAL_BY_TOPIC, static_cast<dds_duration_t>(kServerLeaseS * 1e9));
      break;
    case QosKind::kPlans:
      dds_qset_reliability(q, DDS_RELIABILITY_RELIABLE, DDS_MSECS(100));
      dds_qset_history(q, DDS_HISTORY_KEEP_LAST, 1);
      dds_qset_durability(q, DDS_DURABILITY_TRANSIENT_LOCAL);
      break;
  }
}

dds_entity_t check(const char* call, dds_entity_t handle) {
  if (handle < 0) throw DdsError(call, handle);
  return handle;
}

}  // namespace

DdsError::DdsError(const std::string& call, dds_return_t code)
    : std::runtime_error(call + " failed: " + dds_strretcode(code) +
                         (code == DDS_RETCODE_NOT_ALLOWED_BY_SECURITY
                              ? " (the participant's DDS Security permissions do not allow this topic)"
                              : " (is CYCLONEDDS_URI set to a configuration this host can use?)")) {}

void Entity::reset() {
  if (handle_ > 0) dds_delete(handle_);
  handle_ = 0;
}

Entity createParticipant(const std::string& enclave_dir) {
  if (enclave_dir.empty())
    return Entity(check("dds_create_participant", dds_create_participant(DDS_DOMAIN_DEFAULT, nullptr, nullptr)));
  const EnclaveFiles files = enclaveFiles(enclave_dir);
  checkEnclave(files);
  Qos qos;
  applySecurity(qos.q, files);
  const dds_entity_t participant = dds_create_participant(DDS_DOMAIN_DEFAULT, qos.q, nullptr);
  if (participant < 0)
    throw DdsSecurityError(enclave_dir, std::string("Cyclone DDS refused the secure participant: ") +
                                            dds_strretcode(participant) + " (Cyclone's log on stderr says why)");
  return Entity(participant);
}

Entity createTopic(const Entity& participant, const dds_topic_descriptor_t* type, const std::string& name,
                   QosKind kind) {
  Qos qos;
  apply(qos.q, kind, true);
  return Entity(check("dds_create_topic", dds_create_topic(participant.get(), type, name.c_str(), qos.q, nullptr)));
}

std::uint32_t matchedCount(const Entity& endpoint, bool reader) {
  if (reader) {
    dds_subscription_matched_status_t s{};
    if (dds_get_subscription_matched_status(endpoint.get(), &s) < 0) return 0;
    return s.current_count;
  }
  dds_publication_matched_status_t s{};
  if (dds_get_publication_matched_status(endpoint.get(), &s) < 0) return 0;
  return s.current_count;
}

namespace detail {

Entity createWriter(const Entity& participant, const Entity& topic, QosKind kind, std::int32_t ownership_strength) {
  Qos qos;
  apply(qos.q, kind, false);
  if (kind == QosKind::kServers) dds_qset_ownership_strength(qos.q, ownership_strength);
  return Entity(check("dds_create_writer", dds_create_writer(participant.get(), topic.get(), qos.q, nullptr)));
}

Entity createReader(const Entity& participant, const Entity& topic, QosKind kind) {
  Qos qos;
  apply(qos.q, kind, true);
  return Entity(check("dds_create_reader", dds_create_reader(participant.get(), topic.get(), qos.q, nullptr)));
}

Entity createGroup(const Entity& participant, const std::string& partition, bool subscriber) {
  if (partition.empty()) return Entity();
  Qos qos;
  dds_qset_partition1(qos.q, partition.c_str());
  if (subscriber)
    return Entity(check("dds_create_subscriber", dds_create_subscriber(participant.get(), qos.q, nullptr)));
  return Entity(check("dds_create_publisher", dds_create_publisher(participant.get(), qos.q, nullptr)));
}

}  // namespace detail

}  // namespace intent::dds
