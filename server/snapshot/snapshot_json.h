#pragma once
// The wire form of snapshots (schemas/agents.schema.json, tracks, stream, agent, cameras).

#include <nlohmann/json.hpp>

#include "common/parallel_for.h"

#include "snapshot/snapshot.h"

namespace intent::server {

nlohmann::json agentJson(const AgentView& agent, const std::vector<inference::Goal>& goals);
nlohmann::json agentsJson(const Snapshot& s);
nlohmann::json tracksJson(const Snapshot& s);
nlohmann::json camerasJson(const Snapshot& s);
nlohmann::json streamJson(const Snapshot& s);
// One agent with its recent posterior history; nullopt-like null json when unknown.
nlohmann::json agentDetailJson(const Snapshot& s, const std::string& id);
// The stream message of s as a tree (streamJson(s)), built once per snapshot on first use, by
// whichever thread asks first; safe to call from several threads.
const nlohmann::json& streamDocument(const Snapshot& s);
// Fills the serialised strings of a snapshot being built. With an
// executor, each agent's and track's JSON is built and written on its workers, then joined:
// the bytes are the same as the serial form's.
void serialise(Snapshot& s);
void serialise(Snapshot& s, ParallelFor& executor);

}  // namespace intent::server
