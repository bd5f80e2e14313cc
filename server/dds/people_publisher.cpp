#include "dds/people_publisher.h"

#include <charconv>
#include <cmath>
#include <string>
#include <vector>

namespace intent::server {

namespace {

// The C types point into storage the caller keeps alive for the write (nothing is owned:
// _release = false, and dds_write copies).
template <class Seq, class T>
void borrow(Seq& seq, std::vector<T>& items) {
  seq._maximum = seq._length = static_cast<std::uint32_t>(items.size());
  seq._buffer = items.data();
  seq._release = false;
}

char* text(const std::string& s) { return const_cast<char*>(s.c_str()); }

std_msgs_msg_dds__Header_ header(double stamp_s) {
  const long long ns = std::llround(std::max(0.0, stamp_s) * 1e9);
  std_msgs_msg_dds__Header_ h{};
  h.stamp.sec = static_cast<std::int32_t>(ns / 1000000000);
  h.stamp.nanosec = static_cast<std::uint32_t>(ns % 1000000000);
  h.frame_id = const_cast<char*>(kRosFrame);
  return h;
}

geometry_msgs_msg_dds__Point_ point(Vec2 v) { return {v.x, v.y, 0.0}; }

// "p<track>" -> track; an id of any other form (none today) -> 0.
std::uint64_t trackId(const std::string& agent_id) {
  std::uint64_t id = 0;
  if (agent_id.size() > 1 && agent_id[0] == 'p')
    std::from_chars(agent_id.data() + 1, agent_id.data() + agent_id.size(), id);
  return id;
}

}  // namespace

PeoplePublisher::PeoplePublisher(const dds::Entity& participant, observability::Log& log)
    : log_(log),
      people_(participant, &intent_msgs_msg_dds__People__desc, kPeopleTopic, dds::QosKind::kCommands),
      intents_(participant, &intent_msgs_msg_dds__Intents__desc, kIntentsTopic, dds::QosKind::kCommands),
      poses_(participant, &geometry_msgs_msg_dds__PoseArray__desc, kPeoplePosesTopic, dds::QosKind::kCommands) {}

PeoplePublisher::~PeoplePublisher() { stop(); }

void PeoplePublisher::start() {
  std::lock_guard lock(mutex_);
  if (running_) return;
  running_ = true;
  stopping_ = false;
  thread_ = std::thread([this] { run(); });
}

void PeoplePublisher::stop() {
  {
    std::lock_guard lock(mutex_);
    if (!running_) return;
    stopping_ = true;
  }
  wake_.notify_one();
  if (thread_.joinable()) thread_.join();
  std::lock_guard lock(mutex_);
  running_ = false;
}

void PeoplePublisher::offer(const SnapshotPtr& snapshot) {
  {
    std::lock_guard lock(mutex_);
    if (pending_) ++replaced_;
    pending_ = snapshot;
  }
  wake_.notify_one();
}

std::uint64_t PeoplePublisher::published() const {
  std::lock_guard lock(mutex_);
  return published_;
}

std::uint64_t PeoplePublisher::replaced() const {
  std::lock_guard lock(mutex_);
  return replaced_;
}

void PeoplePublisher::run() {
  while (true) {
    SnapshotPtr s;
    {
      std::unique_lock lock(mutex_);
      wake_.wait(lock, [&] { return stopping_ || pending_; });
      if (stopping_) return;
      s = std::move(pending_);
      pending_.reset();
    }
    publish(*s);
    std::lock_guard lock(mutex_);
    ++published_;
  }
}

void PeoplePublisher::publish(const Snapshot& s) {
  // People and their poses.
  std::vector<intent_msgs_msg_dds__Person_> people;
  std::vector<geometry_msgs_msg_dds__Pose_> poses;
  for (const auto& a : s.agents) {
    if (a.robot) continue;
    intent_msgs_msg_dds__Person_ p{};
    p.id = text(a.id);
    p.track_id = trackId(a.id);
    p.position = point(a.position);
    p.velocity = {a.velocity.x, a.velocity.y, 0.0};
    const double cov[4] = {a.covariance.xx, a.covariance.xy, a.covariance.xy, a.covariance.yy};
    std::copy(std::begin(cov), std::end(cov), p.position_covariance);
    people.push_back(p);
    const double heading = std::atan2(a.velocity.y, a.velocity.x);  // about the vertical axis
    poses.push_back({point(a.position), {0.0, 0.0, std::sin(heading / 2), std::cos(heading / 2)}});
  }
  intent_msgs_msg_dds__People_ people_msg{};
  people_msg.header = header(s.stamp_s);
  borrow(people_msg.people, people);
  geometry_msgs_msg_dds__PoseArray_ poses_msg{};
  poses_msg.header = header(s.stamp_s);
  borrow(poses_msg.poses, poses);

  // Intents: every agent's posterior over the snapshot's goals, and its predicted path.
  std::vector<std::vector<intent_msgs_msg_dds__GoalProbability_>> goals(s.agents.size());
  std::vector<std::vector<geometry_msgs_msg_dds__Point_>> paths(s.agents.size());
  std::vector<intent_msgs_msg_dds__Intent_> intents;
  for (std::size_t i = 0; i < s.agents.size(); ++i) {
    const auto& a = s.agents[i];
    for (std::size_t g = 0; g < s.goals.size() && g < a.posterior.size(); ++g)
      goals[i].push_back({s.goals[g].id, text(s.goals[g].name), point(s.goals[g].position), a.posterior[g]});
    for (const auto& q : a.predicted_path) paths[i].push_back(point(q));
    intent_msgs_msg_dds__Intent_ in{};
    in.agent_id = text(a.id);
    in.robot = a.robot;
    in.most_likely_goal = a.most_likely_goal;
    in.expected_time_to_goal = a.expected_time_to_goal_s;
    borrow(in.goals, goals[i]);
    borrow(in.predicted_path, paths[i]);
    intents.push_back(in);
  }
  intent_msgs_msg_dds__Intents_ intents_msg{};
  intents_msg.header = header(s.inference_stamp_s);
  borrow(intents_msg.intents, intents);

  // All three are written whatever one of them says.
  const bool people_ok = people_.write(people_msg);
  const bool poses_ok = poses_.write(poses_msg);
  const bool intents_ok = intents_.write(intents_msg);
  const bool ok = people_ok && poses_ok && intents_ok;
  if (!ok) log_.warn("DDS refused a people/intents sample (tick " + std::to_string(s.tick) + ")");
}

}  // namespace intent::server
