#pragma once
// Each agent's recent goal posteriors, oldest first, as GET /v1/agents/{id} serves them. It grows
// on inference updates only (a snapshot published for data that arrived between two carries the
// same posteriors again), keeps at most `length` entries an agent, and forgets the agents an
// update no longer has. The live pipeline and a replay of recorded snapshots keep it alike.

#include <cstddef>
#include <deque>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "snapshot/snapshot.h"

namespace intent::server {

class PosteriorHistory {
 public:
  explicit PosteriorHistory(std::size_t length) : length_(length) {}

  // An inference update at site time stamp_s: each agent's posterior joins its history.
  void update(double stamp_s, const std::vector<AgentView>& agents) {
    std::map<std::string, std::deque<std::shared_ptr<const HistoryEntry>>> kept;
    for (const auto& a : agents) {
      auto& h = by_agent_[a.id];
      h.push_back(std::make_shared<const HistoryEntry>(HistoryEntry{stamp_s, a.posterior}));
      while (h.size() > length_) h.pop_front();
      kept[a.id] = std::move(h);
    }
    by_agent_ = std::move(kept);
  }
  void clear() { by_agent_.clear(); }
  // What a snapshot carries (Snapshot::history).
  std::map<std::string, std::vector<std::shared_ptr<const HistoryEntry>>> entries() const {
    std::map<std::string, std::vector<std::shared_ptr<const HistoryEntry>>> out;
    for (const auto& [id, h] : by_agent_) out[id] = {h.begin(), h.end()};
    return out;
  }

 private:
  std::size_t length_;
  std::map<std::string, std::deque<std::shared_ptr<const HistoryEntry>>> by_agent_;
};

}  // namespace intent::server
