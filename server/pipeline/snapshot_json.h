#pragma once
// The wire form of snapshots (schemas/agents.schema.json, tracks, stream, agent, cameras).

#include <nlohmann/json.hpp>

#include "pipeline/snapshot.h"

namespace intent::server {

nlohmann::json agentJson(const AgentView& agent, const std::vector<inference::Goal>& goals);
nlohmann::json agentsJson(const Snapshot& s);
nlohmann::json tracksJson(const Snapshot& s);
nlohmann::json camerasJson(const Snapshot& s);
nlohmann::json streamJson(const Snapshot& s);
// One agent with its recent posterior history; nullopt-like null json when unknown.
nlohmann::json agentDetailJson(const Snapshot& s, const std::string& id);
// Fills the serialised strings and the stream document of a snapshot being built.
void serialise(Snapshot& s);

}  // namespace intent::server
