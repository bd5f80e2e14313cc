#include "http/foxglove_hub.h"

#include <algorithm>
#include <cmath>

#include <boost/asio/post.hpp>

namespace intent::server {

namespace {

std::uint64_t nanos(double s) { return static_cast<std::uint64_t>(std::llround(std::max(0.0, s) * 1e9)); }

// Distinguishes one intentd run from the next (the spec's sessionId: a client that reconnects
// to a new session drops what it cached).
std::string sessionId() {
  return std::to_string(
      std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::system_clock::now().time_since_epoch())
          .count());
}

}  // namespace

FoxgloveHub::FoxgloveHub(const SiteConfig& site, boost::asio::io_context& io, std::size_t max_clients,
                         observability::Log& log)
    : channels_(foxgloveChannels(recording::sessionChannels(site))),
      server_info_(serverInfoMessage(site.name, sessionId()).dump()),
      advertise_(advertiseMessage(channels_).dump()),
      strand_(boost::asio::make_strand(io)),
      encoder_(site),
      max_clients_(max_clients),
      log_(log) {
  auto tick = std::make_shared<FoxgloveTick>();
  const auto site_message = encoder_.site();
  tick->messages.push_back({channelId(site_message.topic), site_message.data});
  site_tick_ = std::move(tick);
}

std::uint32_t FoxgloveHub::channelId(const std::string& topic) const {
  for (const auto& c : channels_)
    if (c.channel.topic == topic) return c.id;
  return 0;
}

bool FoxgloveHub::add(const std::shared_ptr<FoxgloveClient>& client) {
  std::lock_guard lock(mutex_);
  std::erase_if(clients_, [](const auto& w) { return w.expired(); });
  if (clients_.size() >= max_clients_) return false;
  clients_.push_back(client);
  client_count_.store(clients_.size());
  return true;
}

std::vector<std::shared_ptr<FoxgloveClient>> FoxgloveHub::live() {
  std::vector<std::shared_ptr<FoxgloveClient>> out;
  std::lock_guard lock(mutex_);
  std::erase_if(clients_, [](const auto& w) { return w.expired(); });
  client_count_.store(clients_.size());
  for (const auto& w : clients_)
    if (auto c = w.lock()) out.push_back(std::move(c));
  return out;
}

void FoxgloveHub::closeAll() {
  auto clients = live();
  {
    std::lock_guard lock(mutex_);
    clients_.clear();
    client_count_.store(0);
  }
  for (const auto& c : clients) c->close();
}

std::size_t FoxgloveHub::size() { return live().size(); }

void FoxgloveHub::onTick(const TickInputs* inputs, const SnapshotPtr& snapshot, const std::vector<CameraImage>& images,
                         const std::vector<RobotCommand>& commands) {
  const double stamp_s = inputs ? inputs->stamp_s : snapshot ? snapshot->stamp_s : last_stamp_s_.load();
  last_stamp_s_.store(stamp_s);
  if (client_count_.load() == 0) return;
  auto work = std::make_shared<Work>();
  if (inputs) work->inputs = *inputs;
  work->snapshot = snapshot;
  work->images = images;  // shared JPEG bytes, not copies
  work->commands = commands;
  work->stamp_s = stamp_s;
  post(std::move(work));
}

void FoxgloveHub::onCommand(const RobotCommand& command) {
  if (client_count_.load() == 0) return;
  auto work = std::make_shared<Work>();
  work->commands.push_back(command);
  work->stamp_s = last_stamp_s_.load();
  post(std::move(work));
}

void FoxgloveHub::post(std::shared_ptr<Work> work) {
  if (encodes_waiting_.fetch_add(1) >= kMaxEncodesWaiting) {
    encodes_waiting_.fetch_sub(1);
    counters_.ticks_dropped_encoding.fetch_add(1);
    return;
  }
  boost::asio::post(strand_, [this, work = std::move(work)] {
    encodeAndOffer(*work);
    encodes_waiting_.fetch_sub(1);
  });
}

void FoxgloveHub::encodeAndOffer(const Work& work) {
  auto tick = std::make_shared<FoxgloveTick>();
  tick->timestamp_ns = nanos(work.stamp_s);
  if (work.snapshot) {
    tick->inputs_taken = work.snapshot->inputs_taken;
    tick->arrived = work.snapshot->arrived;
  }
  try {
    for (auto& m :
         encoder_.tick(work.inputs ? &*work.inputs : nullptr, work.snapshot.get(), work.images, work.commands))
      tick->messages.push_back({channelId(m.topic), std::move(m.data)});
  } catch (const std::exception& e) {
    // Encoding fails only on a bug (an unknown schema): the tick is lost to Foxglove clients,
    // never the pipeline or the I/O thread.
    log_.error(std::string("Foxglove tick not encoded: ") + e.what());
    counters_.ticks_dropped_encoding.fetch_add(1);
    return;
  }
  if (tick->messages.empty()) return;
  counters_.ticks_encoded.fetch_add(1);
  const FoxgloveTickPtr shared = std::move(tick);
  for (const auto& c : live()) c->offer(shared);
}

std::string FoxgloveHub::summary() const {
  const auto encoded = counters_.ticks_encoded.load();
  if (encoded == 0) return "";
  return "Foxglove feed: " + std::to_string(encoded) + " ticks encoded, " +
         std::to_string(counters_.ticks_dropped_encoding.load()) + " dropped before encoding, " +
         std::to_string(counters_.ticks_replaced.load()) + " replaced in a slow client's slot, " +
         std::to_string(counters_.messages_sent.load()) + " messages sent";
}

}  // namespace intent::server
