#include "recording/foxglove_messages.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <functional>
#include <set>
#include <stdexcept>

#include <google/protobuf/descriptor.h>
#include <google/protobuf/descriptor.pb.h>

#include "foxglove/FrameTransform.pb.h"
#include "foxglove/Log.pb.h"
#include "foxglove/PointCloud.pb.h"
#include "foxglove/PosesInFrame.pb.h"
#include "foxglove/SceneUpdate.pb.h"

#include "recording/foxglove_time.h"

namespace intent::recording {

namespace {

void point(foxglove::Point3* p, Vec2 v, double z = 0.0) {
  p->set_x(v.x);
  p->set_y(v.y);
  p->set_z(z);
}

void pose(foxglove::Pose* p, Vec2 position, double heading_rad, double z = 0.0) {
  p->mutable_position()->set_x(position.x);
  p->mutable_position()->set_y(position.y);
  p->mutable_position()->set_z(z);
  p->mutable_orientation()->set_z(std::sin(heading_rad / 2));  // about the vertical axis
  p->mutable_orientation()->set_w(std::cos(heading_rad / 2));
}

void colour(foxglove::Color* c, double r, double g, double b, double a = 1.0) {
  c->set_r(r);
  c->set_g(g);
  c->set_b(b);
  c->set_a(a);
}

foxglove::SceneEntity* entity(foxglove::SceneUpdate& u, double t, const std::string& id) {
  auto* e = u.add_entities();
  setFoxgloveStamp(e->mutable_timestamp(), t);
  e->set_frame_id(kWorldFrame);
  e->set_id(id);
  return e;
}

void line(foxglove::SceneEntity* e, foxglove::LinePrimitive_Type type, const std::vector<Vec2>& points, double z,
          double thickness, double r, double g, double b) {
  auto* l = e->add_lines();
  l->set_type(type);
  l->set_thickness(thickness);
  l->mutable_pose()->mutable_orientation()->set_w(1.0);
  for (const auto& p : points) point(l->add_points(), p, z);
  colour(l->mutable_color(), r, g, b);
}

std::string poses(const server::Snapshot& s, bool robots) {
  foxglove::PosesInFrame m;
  setFoxgloveStamp(m.mutable_timestamp(), s.stamp_s);
  m.set_frame_id(kWorldFrame);
  for (const auto& a : s.agents)
    if (a.robot == robots) pose(m.add_poses(), a.position, std::atan2(a.velocity.y, a.velocity.x));
  return m.SerializeAsString();
}

std::string points(const server::Snapshot& s) {
  foxglove::PointCloud m;
  setFoxgloveStamp(m.mutable_timestamp(), s.stamp_s);
  m.set_frame_id(kWorldFrame);
  m.mutable_pose()->mutable_orientation()->set_w(1.0);
  const char* names[] = {"x", "y", "z", "p"};
  for (std::uint32_t i = 0; i < 4; ++i) {
    auto* f = m.add_fields();
    f->set_name(names[i]);
    f->set_offset(4 * i);
    f->set_type(foxglove::PackedElementField_NumericType_FLOAT32);
  }
  m.set_point_stride(16);
  std::string data;
  for (const auto& a : s.agents) {
    double best = 0.0;
    for (double p : a.posterior) best = std::max(best, p);
    const float v[4] = {static_cast<float>(a.position.x), static_cast<float>(a.position.y), 0.0f,
                        static_cast<float>(best)};
    data.append(reinterpret_cast<const char*>(v), sizeof v);  // little-endian on every target we build for
  }
  m.set_data(std::move(data));
  return m.SerializeAsString();
}

std::string scene(const server::Snapshot& s, const server::SiteConfig& site) {
  foxglove::SceneUpdate u;
  // Everything is re-sent each tick: drop what the last tick drew (agents that left, old paths).
  auto* d = u.add_deletions();
  setFoxgloveStamp(d->mutable_timestamp(), s.stamp_s);
  d->set_type(foxglove::SceneEntityDeletion_Type_ALL);

  const auto& f = site.floor;
  line(entity(u, s.stamp_s, "floor"), foxglove::LinePrimitive_Type_LINE_LOOP,
       {f.min, {f.max.x, f.min.y}, f.max, {f.min.x, f.max.y}}, 0.0, 0.03, 0.6, 0.6, 0.6);
  if (!site.walls.empty()) {
    std::vector<Vec2> segs;
    for (const auto& w : site.walls) {
      segs.push_back(w.a);
      segs.push_back(w.b);
    }
    line(entity(u, s.stamp_s, "walls"), foxglove::LinePrimitive_Type_LINE_LIST, segs, 0.0, 0.08, 0.3, 0.3, 0.3);
  }
  std::map<int, int> heading;
  for (const auto& a : s.agents) ++heading[a.most_likely_goal];
  for (const auto& g : s.goals) {
    auto* e = entity(u, s.stamp_s, "goal/" + std::to_string(g.id));
    auto* c = e->add_cylinders();
    pose(c->mutable_pose(), g.position, 0.0, 0.01);
    c->mutable_size()->set_x(2 * g.radius_m);
    c->mutable_size()->set_y(2 * g.radius_m);
    c->mutable_size()->set_z(0.02);
    c->set_bottom_scale(1.0);
    c->set_top_scale(1.0);
    // Redder with more agents heading there.
    const double load = std::min(1.0, heading[g.id] / 4.0);
    colour(c->mutable_color(), 0.2 + 0.8 * load, 0.6 * (1 - load), 0.2, 0.5);
    auto* t = e->add_texts();
    pose(t->mutable_pose(), g.position, 0.0, 0.3);
    t->set_billboard(true);
    t->set_font_size(14);
    t->set_scale_invariant(true);
    colour(t->mutable_color(), 1, 1, 1);
    t->set_text(g.name.empty() ? "goal " + std::to_string(g.id) : g.name);
  }
  for (const auto& c : site.cameras) {
    const auto fp = server::cameraFootprint(c);
    if (fp.size() >= 3)
      line(entity(u, s.stamp_s, "camera/" + c.id), foxglove::LinePrimitive_Type_LINE_LOOP, fp, 0.0, 0.02, 0.2, 0.5,
           1.0);
  }
  for (const auto& a : s.agents) {
    if (a.predicted_path.empty()) continue;
    std::vector<Vec2> path{a.position};
    path.insert(path.end(), a.predicted_path.begin(), a.predicted_path.end());
    line(entity(u, s.stamp_s, "path/" + a.id), foxglove::LinePrimitive_Type_LINE_STRIP, path, 0.02, 0.03,
         a.robot ? 1.0 : 0.1, a.robot ? 0.6 : 0.8, 0.1);
  }
  return u.SerializeAsString();
}

const google::protobuf::Descriptor* descriptorOf(const std::string& schema) {
  if (schema == "foxglove.FrameTransform") return foxglove::FrameTransform::descriptor();
  if (schema == "foxglove.PosesInFrame") return foxglove::PosesInFrame::descriptor();
  if (schema == "foxglove.PointCloud") return foxglove::PointCloud::descriptor();
  if (schema == "foxglove.SceneUpdate") return foxglove::SceneUpdate::descriptor();
  if (schema == "foxglove.Log") return foxglove::Log::descriptor();
  throw std::invalid_argument("no Foxglove schema '" + schema + "' in this build");
}

}  // namespace

std::vector<FoxgloveTopic> foxgloveTopics() {
  return {{"/tf", "foxglove.FrameTransform"},          {"/agents/people", "foxglove.PosesInFrame"},
          {"/agents/robots", "foxglove.PosesInFrame"}, {"/agents/points", "foxglove.PointCloud"},
          {"/scene", "foxglove.SceneUpdate"},          {"/log", "foxglove.Log"},
          {"/robots/commands", "foxglove.SceneUpdate"}};
}

std::string foxgloveDescriptorSet(const std::string& schema) { return descriptorSetOf(*descriptorOf(schema)); }

std::string descriptorSetOf(const google::protobuf::Descriptor& message) {
  google::protobuf::FileDescriptorSet set;
  std::set<std::string> added;
  // Imports first, each file once: readers build their pool in order.
  std::function<void(const google::protobuf::FileDescriptor*)> add = [&](const google::protobuf::FileDescriptor* f) {
    if (!added.insert(f->name()).second) return;
    for (int i = 0; i < f->dependency_count(); ++i) add(f->dependency(i));
    f->CopyTo(set.add_file());
  };
  add(message.file());
  return set.SerializeAsString();
}

std::vector<EncodedMessage> foxgloveMessages(const server::Snapshot& s, const server::SiteConfig& site) {
  foxglove::FrameTransform tf;
  setFoxgloveStamp(tf.mutable_timestamp(), s.stamp_s);
  tf.set_parent_frame_id(kRootFrame);
  tf.set_child_frame_id(kWorldFrame);
  tf.mutable_translation()->set_x(0.0);
  tf.mutable_rotation()->set_w(1.0);
  return {{"/tf", tf.SerializeAsString()},
          {"/agents/people", poses(s, false)},
          {"/agents/robots", poses(s, true)},
          {"/agents/points", points(s)},
          {"/scene", scene(s, site)}};
}

EncodedMessage foxgloveLog(double stamp_s, LogLevel level, const std::string& message) {
  foxglove::Log m;
  setFoxgloveStamp(m.mutable_timestamp(), stamp_s);
  m.set_level(static_cast<foxglove::Log_Level>(level));
  m.set_message(message);
  m.set_name("intentd");
  return {"/log", m.SerializeAsString()};
}

EncodedMessage foxgloveCommandArrow(const server::RobotCommand& c) {
  foxglove::SceneUpdate u;
  auto* e = entity(u, c.stamp_s, "command/" + c.robot);
  e->mutable_lifetime()->set_seconds(1);
  const double speed = norm(c.velocity);
  if (c.position && speed > 1e-3) {
    constexpr double kHeadM = 0.12;
    auto* a = e->add_arrows();
    pose(a->mutable_pose(), *c.position, std::atan2(c.velocity.y, c.velocity.x), 0.15);
    a->set_shaft_length(std::max(0.02, speed * 1.0 - kHeadM));  // the arrow spans one second of travel
    a->set_shaft_diameter(0.04);
    a->set_head_length(kHeadM);
    a->set_head_diameter(0.12);
    colour(a->mutable_color(), 1.0, 0.45, 0.0);
  }
  return {"/robots/commands", u.SerializeAsString()};
}

}  // namespace intent::recording
