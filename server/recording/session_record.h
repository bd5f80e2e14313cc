#pragma once
// The project's own channels in a recording, JSON (schema encoding "jsonschema"):
//   /intent/site      once, at the start: the site document as loaded (GET /v1/site)
//   /intent/inputs    every tick (clock and arrival): each camera's detections, robots' poses,
//                     the tick's stamp and kind (TickInputs), doubles at full precision, so
//                     that --reprocess sees bit-identical inputs, and what arrived before the
//                     tick: DDS beliefs and robot poses, a new goal set
//   /intent/snapshot  every published snapshot (inference ticks, ticks that took arrived data):
//                     tracks, agents with posteriors and predicted paths, cameras, goals, stage
//                     latencies, accuracy (what the API serves)
//   /intent/commands  every robot command sent (demo world's robots, DDS bridge)
// The inputs' and commands' schemas are schemas/recording_{inputs,commands}.schema.json.
// Encoders and decoders are inverse: decode(encode(x)) == x for inputs, and for snapshots up to
// the API's own rounding (mm, 1e-6).

#include <string>

#include <nlohmann/json.hpp>

#include "intent/mcap/intent_topics.h"
#include "pipeline/tick_inputs.h"
#include "robots/robot_command.h"
#include "snapshot/snapshot.h"

namespace intent::recording {

nlohmann::json inputsJson(const server::TickInputs& in, const std::vector<std::string>& camera_ids);
// Recordings older than goals / beliefs / robot_poses read as having none.
server::TickInputs inputsFromJson(const nlohmann::json& j);  // throws nlohmann::json::exception

nlohmann::json commandJson(const server::RobotCommand& c);
server::RobotCommand commandFromJson(const nlohmann::json& j);  // throws nlohmann::json::exception

nlohmann::json snapshotRecordJson(const server::Snapshot& s);
// A snapshot without history and unserialised (the replay adds both).
server::Snapshot snapshotFromRecord(const nlohmann::json& j);

// JSON Schemas of the four channels, stored in the file with them (compact).
std::string siteChannelSchema();
std::string inputsChannelSchema();
std::string snapshotChannelSchema();
std::string commandsChannelSchema();

}  // namespace intent::recording
