#include "snapshot/snapshot_json.h"

#include <cmath>
#include <initializer_list>
#include <mutex>
#include <string>
#include <vector>

#include "snapshot/json_text.h"

namespace intent::server {

namespace {

using nlohmann::json;

// Millimetre and micro-probability resolution: the shortest decimal of a rounded double is
// short, which keeps every message small without losing anything a client can use.
double r4(double v) { return std::round(v * 1e4) / 1e4; }
double r6(double v) { return std::round(v * 1e6) / 1e6; }
json vec(Vec2 v) { return json::array({r4(v.x), r4(v.y)}); }

json trackJson(const TrackView& t) {
  return {{"id", t.id},
          {"position", vec(t.position)},
          {"velocity", vec(t.velocity)},
          {"covariance", json::array({json::array({r6(t.covariance.xx), r6(t.covariance.xy)}),
                                      json::array({r6(t.covariance.xy), r6(t.covariance.yy)})})},
          {"age_s", r4(t.age_s)}};
}

}  // namespace

json agentJson(const AgentView& a, const std::vector<inference::Goal>& goals) {
  json g = json::array();
  for (std::size_t i = 0; i < goals.size() && i < a.posterior.size(); ++i)
    g.push_back({{"id", goals[i].id}, {"p", r6(a.posterior[i])}});
  json path = json::array();
  for (const auto& p : a.predicted_path) path.push_back(vec(p));
  json out = {{"id", a.id},
              {"kind", a.robot ? "robot" : "person"},
              {"position", vec(a.position)},
              {"velocity", vec(a.velocity)},
              {"covariance", json::array({json::array({r6(a.covariance.xx), r6(a.covariance.xy)}),
                                          json::array({r6(a.covariance.xy), r6(a.covariance.yy)})})},
              {"goals", g},
              {"most_likely_goal", a.most_likely_goal},
              {"expected_time_to_goal_s", r4(a.expected_time_to_goal_s)},
              {"predicted_path", path}};
  if (a.command) out["command"] = vec(*a.command);  // robots driven by the site's own planner
  return out;
}

json agentsJson(const Snapshot& s) {
  json list = json::array();
  for (const auto& a : s.agents) list.push_back(agentJson(a, s.goals));
  return {{"stamp", r4(s.stamp_s)}, {"tick", s.tick}, {"inference_stamp", r4(s.inference_stamp_s)}, {"agents", list}};
}

json tracksJson(const Snapshot& s) {
  json list = json::array();
  for (const auto& t : s.tracks) list.push_back(trackJson(t));
  return {{"stamp", r4(s.stamp_s)}, {"tracks", list}};
}

json camerasJson(const Snapshot& s) {
  json list = json::array();
  for (const auto& c : s.cameras) {
    json cam = {{"id", c.id},
                {"source", c.source},
                {"status", c.live ? "live" : "stale"},
                {"rate_hz", r4(c.rate_hz)},
                {"last_stamp", c.last_stamp_s ? json(r4(*c.last_stamp_s)) : json(nullptr)},
                {"last_detections", c.last_detections}};
    list.push_back(cam);
  }
  return {{"stamp", r4(s.stamp_s)}, {"cameras", list}};
}

json streamJson(const Snapshot& s) {
  // Keep in step with serialise(), which builds the same message without rebuilding its parts.
  json msg = agentsJson(s);
  msg["type"] = "tick";
  msg["tracks"] = tracksJson(s)["tracks"];
  // Each camera's last stamp lets a client match a frame it sent to the tick that used it.
  msg["cameras"] = camerasJson(s)["cameras"];
  return msg;
}

json agentDetailJson(const Snapshot& s, const std::string& id) {
  for (const auto& a : s.agents) {
    if (a.id != id) continue;
    json out = agentJson(a, s.goals);
    json history = json::array();
    const auto it = s.history.find(id);
    if (it != s.history.end()) {
      for (const auto& h : it->second) {
        json p = json::array();
        for (double v : h->posterior) p.push_back(r6(v));
        history.push_back({{"stamp", r4(h->stamp_s)}, {"p", p}});
      }
    }
    json goal_ids = json::array();
    for (const auto& g : s.goals) goal_ids.push_back(g.id);
    out["history"] = {{"goal_ids", goal_ids}, {"entries", history}};
    out["stamp"] = r4(s.stamp_s);
    return out;
  }
  return nullptr;
}

namespace {

// Already-written JSON values joined as dump() joins them (no spaces): an object of members
// given in the order dump() writes them (sorted by key), each member one written value or an
// array of written values. Written once, into a string of the right size: the agents' texts are
// a megabyte at a thousand people, and each copy of them costs.
struct Member {
  const char* name;  // a plain key, written as dump() writes it: no character to escape
  const std::string* text = nullptr;
  const std::vector<std::string>* items = nullptr;
};

std::string objectOf(std::initializer_list<Member> sorted_members) {
  std::size_t size = 2;
  for (const Member& m : sorted_members) {
    size += std::char_traits<char>::length(m.name) + 4;
    if (m.text) size += m.text->size();
    if (m.items)
      for (const auto& item : *m.items) size += item.size() + 1;
    if (m.items) size += 2;
  }
  std::string out;
  out.reserve(size);
  out += '{';
  bool first = true;
  for (const Member& m : sorted_members) {
    if (!first) out += ',';
    first = false;
    out += '"';
    out += m.name;
    out += "\":";
    if (m.text) out += *m.text;
    if (m.items) {
      out += '[';
      for (std::size_t i = 0; i < m.items->size(); ++i) {
        if (i) out += ',';
        out += (*m.items)[i];
      }
      out += ']';
    }
  }
  out += '}';
  return out;
}

// agentJson(a, goals).dump() and trackJson(t).dump(), written directly (keys in sorted order).
void writeVec(std::string& out, Vec2 v) {
  out += '[';
  json_text::number(out, r4(v.x));
  out += ',';
  json_text::number(out, r4(v.y));
  out += ']';
}

void writeCovariance(std::string& out, const inference::Covariance2& c) {
  out += "[[";
  json_text::number(out, r6(c.xx));
  out += ',';
  json_text::number(out, r6(c.xy));
  out += "],[";
  json_text::number(out, r6(c.xy));
  out += ',';
  json_text::number(out, r6(c.yy));
  out += "]]";
}

void writeAgent(std::string& out, const AgentView& a, const std::vector<inference::Goal>& goals) {
  out.reserve(200 + 24 * a.posterior.size() + 20 * a.predicted_path.size());
  out += '{';
  if (a.command) {
    json_text::key(out, "command");
    writeVec(out, *a.command);
    out += ',';
  }
  json_text::key(out, "covariance");
  writeCovariance(out, a.covariance);
  out += ',';
  json_text::key(out, "expected_time_to_goal_s");
  json_text::number(out, r4(a.expected_time_to_goal_s));
  out += ',';
  json_text::key(out, "goals");
  out += '[';
  for (std::size_t i = 0; i < goals.size() && i < a.posterior.size(); ++i) {
    if (i) out += ',';
    out += "{\"id\":";
    json_text::integer(out, goals[i].id);
    out += ",\"p\":";
    json_text::number(out, r6(a.posterior[i]));
    out += '}';
  }
  out += "],";
  json_text::key(out, "id");
  json_text::string(out, a.id);
  out += ',';
  json_text::key(out, "kind");
  out += a.robot ? "\"robot\"," : "\"person\",";
  json_text::key(out, "most_likely_goal");
  json_text::integer(out, a.most_likely_goal);
  out += ',';
  json_text::key(out, "position");
  writeVec(out, a.position);
  out += ',';
  json_text::key(out, "predicted_path");
  out += '[';
  for (std::size_t i = 0; i < a.predicted_path.size(); ++i) {
    if (i) out += ',';
    writeVec(out, a.predicted_path[i]);
  }
  out += "],";
  json_text::key(out, "velocity");
  writeVec(out, a.velocity);
  out += '}';
}

void writeTrack(std::string& out, const TrackView& t) {
  out += '{';
  json_text::key(out, "age_s");
  json_text::number(out, r4(t.age_s));
  out += ',';
  json_text::key(out, "covariance");
  writeCovariance(out, t.covariance);
  out += ',';
  json_text::key(out, "id");
  json_text::integer(out, t.id);
  out += ',';
  json_text::key(out, "position");
  writeVec(out, t.position);
  out += ',';
  json_text::key(out, "velocity");
  writeVec(out, t.velocity);
  out += '}';
}

}  // namespace

void serialise(Snapshot& s) {
  SerialFor serial;
  serialise(s, serial);
}

void serialise(Snapshot& s, ParallelFor& executor) {
  // Every agent's and track's text once, on the workers, written as dump() writes agentJson()
  // and trackJson() (json_text.h); the documents are joined here from the texts, in the member
  // order dump() uses, so the bytes are dump()'s. No tree: streamDocument() builds one when a
  // reader needs it.
  const std::size_t na = s.agents.size(), nt = s.tracks.size();
  std::vector<std::string> agent_text(na), track_text(nt);
  executor.run(na + nt, [&](std::size_t, std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i) {
      if (i < na) {
        writeAgent(agent_text[i], s.agents[i], s.goals);
      } else {
        writeTrack(track_text[i - na], s.tracks[i - na]);
      }
    }
  });
  const std::string stamp = json(r4(s.stamp_s)).dump(), tick = json(s.tick).dump(),
                    inference_stamp = json(r4(s.inference_stamp_s)).dump(),
                    camera_list = camerasJson(s)["cameras"].dump(), type = "\"tick\"";
  // The three documents at once, each on a worker of its own when there are workers.
  std::string agents, tracks, stream;
  executor.run(3, [&](std::size_t, std::size_t begin, std::size_t end) {
    for (std::size_t k = begin; k < end; ++k) {
      if (k == 0)
        agents = objectOf({{"agents", nullptr, &agent_text},
                           {"inference_stamp", &inference_stamp},
                           {"stamp", &stamp},
                           {"tick", &tick}});
      if (k == 1) tracks = objectOf({{"stamp", &stamp}, {"tracks", nullptr, &track_text}});
      if (k == 2)
        stream = objectOf({{"agents", nullptr, &agent_text},
                           {"cameras", &camera_list},
                           {"inference_stamp", &inference_stamp},
                           {"stamp", &stamp},
                           {"tick", &tick},
                           {"tracks", nullptr, &track_text},
                           {"type", &type}});
    }
  });
  s.agents_json = std::make_shared<const std::string>(std::move(agents));
  s.tracks_json = std::make_shared<const std::string>(std::move(tracks));
  s.stream_json = std::make_shared<const std::string>(std::move(stream));
}

const nlohmann::json& streamDocument(const Snapshot& s) {
  std::call_once(s.stream_tree->once, [&] { s.stream_tree->document = streamJson(s); });
  return s.stream_tree->document;
}

}  // namespace intent::server
