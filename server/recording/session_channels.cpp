#include "recording/session_channels.h"

#include "recording/camera_messages.h"
#include "recording/foxglove_messages.h"
#include "recording/session_record.h"

namespace intent::recording {

std::vector<SessionChannel> sessionChannels(const server::SiteConfig& site) {
  std::vector<SessionChannel> out;
  const auto json_channel = [&](const char* topic, std::string schema) {
    out.push_back({topic, "json", topic, "jsonschema", std::move(schema)});
  };
  json_channel(kSiteTopic, siteChannelSchema());
  json_channel(kInputsTopic, inputsChannelSchema());
  json_channel(kSnapshotTopic, snapshotChannelSchema());
  json_channel(kCommandsTopic, commandsChannelSchema());
  for (const auto& t : foxgloveTopics())
    out.push_back({t.topic, "protobuf", t.schema, "protobuf", foxgloveDescriptorSet(t.schema)});
  for (const auto& c : site.cameras) {
    if (!c.is<server::FramesCameraConfig>()) continue;
    for (const auto& t : cameraTopics(c.id))
      out.push_back({t.topic, "protobuf", t.schema, "protobuf", cameraDescriptorSet(t.schema)});
  }
  return out;
}

}  // namespace intent::recording
