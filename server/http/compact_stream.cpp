#include "http/compact_stream.h"

#include <cmath>
#include <iterator>
#include <unordered_set>

#include "http/cbor_writer.h"

namespace intent::server {

namespace {

std::int64_t quantised(double v, double resolution) { return std::llround(v / resolution); }

// One agent member: its quantised values, the client's, and whether the client asked for it.
struct Member {
  const char* key;
  std::vector<std::int64_t> now;
  std::vector<std::int64_t>* held;
  bool wanted;
};

// Whether the member goes out: asked for, and its length or a value changed (a new length
// restarts the client's copy from zeros, so the changes are then the values themselves).
bool changed(const Member& m) {
  if (!m.wanted) return false;
  if (m.held->size() != m.now.size()) {
    m.held->assign(m.now.size(), 0);
    return true;  // the client learns the new length even if every value is 0
  }
  return *m.held != m.now;
}

// The member's changes; the client's copy becomes the values.
void writeChanges(CborWriter& out, const Member& m) {
  out.text(m.key);
  out.array(m.now.size());
  for (std::size_t i = 0; i < m.now.size(); ++i) out.integer(m.now[i] - (*m.held)[i]);
  *m.held = m.now;
}

bool wants(const Subscription& sub, const char* field) { return sub.fields.empty() || sub.fields.contains(field); }

}  // namespace

std::string CompactStream::next(const Snapshot& s, const Subscription& sub) {
  std::vector<int> goal_ids;
  for (const auto& g : s.goals) goal_ids.push_back(g.id);
  if (goal_ids != goal_ids_) {  // posteriors are over other goals now: start over
    held_.clear();
    key_ = true;
    goal_ids_ = goal_ids;
  }

  CborWriter agents;
  std::size_t kept = 0;
  std::unordered_set<std::string> seen;
  for (const AgentView& a : s.agents) {
    if (!sub.keeps(a.id, a.position)) continue;
    seen.insert(a.id);
    if (writeAgent(agents, a, sub)) ++kept;
  }
  const std::vector<std::string> gone = forgetAllBut(seen);

  std::string bytes = head(s, kept);
  bytes += agents.bytes();
  CborWriter tail;
  tail.text("gone");
  tail.array(gone.size());
  for (const auto& id : gone) tail.text(id);
  bytes += tail.bytes();
  key_ = false;
  return bytes;
}

bool CompactStream::writeAgent(CborWriter& agents, const AgentView& a, const Subscription& sub) {
  const CompactResolution& r = resolution_;
  const auto [it, is_new] = held_.try_emplace(a.id);
  Held& h = it->second;
  std::vector<std::int64_t> g, path, cmd;
  for (double p : a.posterior) g.push_back(quantised(p, r.probability));
  for (const Vec2& p : a.predicted_path) {
    path.push_back(quantised(p.x, r.path_m));
    path.push_back(quantised(p.y, r.path_m));
  }
  if (a.command) cmd = {quantised(a.command->x, r.velocity_mps), quantised(a.command->y, r.velocity_mps)};
  const Member members[] = {
      {"p",
       {quantised(a.position.x, r.position_m), quantised(a.position.y, r.position_m)},
       &h.p,
       wants(sub, "position")},
      {"v",
       {quantised(a.velocity.x, r.velocity_mps), quantised(a.velocity.y, r.velocity_mps)},
       &h.v,
       wants(sub, "velocity")},
      {"c",
       {quantised(a.covariance.xx, r.covariance_m2), quantised(a.covariance.xy, r.covariance_m2),
        quantised(a.covariance.yy, r.covariance_m2)},
       &h.c,
       wants(sub, "covariance")},
      {"g", std::move(g), &h.g, wants(sub, "goals")},
      {"m", {a.most_likely_goal}, &h.m, wants(sub, "most_likely_goal")},
      {"t", {quantised(a.expected_time_to_goal_s, r.time_s)}, &h.t, wants(sub, "expected_time_to_goal_s")},
      {"path", std::move(path), &h.path, wants(sub, "predicted_path")},
      {"cmd", std::move(cmd), &h.cmd, wants(sub, "command")},
  };
  std::size_t pairs = 1;
  bool any[std::size(members)];
  for (std::size_t i = 0; i < std::size(members); ++i) pairs += (any[i] = changed(members[i]));
  const bool with_kind = is_new && wants(sub, "kind");
  pairs += with_kind;
  if (pairs == 1 && !is_new) return false;  // nothing new about this agent
  agents.map(pairs);
  agents.text("id");
  agents.text(a.id);
  if (with_kind) {
    agents.text("kind");
    agents.text(a.robot ? "robot" : "person");
  }
  for (std::size_t i = 0; i < std::size(members); ++i)
    if (any[i]) writeChanges(agents, members[i]);
  return true;
}

std::vector<std::string> CompactStream::forgetAllBut(const std::unordered_set<std::string>& seen) {
  std::vector<std::string> gone;
  for (auto it = held_.begin(); it != held_.end();) {
    if (seen.contains(it->first)) {
      ++it;
    } else {
      gone.push_back(it->first);
      it = held_.erase(it);
    }
  }
  return gone;
}

std::string CompactStream::head(const Snapshot& s, std::size_t agents) const {
  const CompactResolution& r = resolution_;
  CborWriter out;
  out.map(key_ ? 8 : 6);
  out.text("type");
  out.text(key_ ? "key" : "delta");
  out.text("tick");
  out.integer(static_cast<std::int64_t>(s.tick));
  out.text("stamp");
  out.number(s.stamp_s);
  out.text("inference_stamp");
  out.number(s.inference_stamp_s);
  if (key_) {
    out.text("goals");
    out.array(goal_ids_.size());
    for (int id : goal_ids_) out.integer(id);
    out.text("scale");
    out.map(6);
    for (const auto& [name, value] :
         {std::pair{"position_m", r.position_m}, std::pair{"velocity_mps", r.velocity_mps},
          std::pair{"covariance_m2", r.covariance_m2}, std::pair{"probability", r.probability},
          std::pair{"time_s", r.time_s}, std::pair{"path_m", r.path_m}}) {
      out.text(name);
      out.number(value);
    }
  }
  out.text("agents");
  out.array(agents);
  return out.take();
}

}  // namespace intent::server
