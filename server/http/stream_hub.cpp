#include "http/stream_hub.h"

#include <algorithm>

namespace intent::server {

bool StreamHub::add(const std::shared_ptr<StreamClient>& client) {
  std::lock_guard lock(mutex_);
  std::erase_if(clients_, [](const auto& w) { return w.expired(); });
  if (clients_.size() >= max_clients_) return false;
  clients_.push_back(client);
  return true;
}

void StreamHub::broadcast(const SnapshotPtr& snapshot) {
  // Collect under the lock, offer outside it: offer() posts, and a session being destroyed on
  // another thread must not wait for us.
  std::vector<std::shared_ptr<StreamClient>> live;
  {
    std::lock_guard lock(mutex_);
    std::erase_if(clients_, [](const auto& w) { return w.expired(); });
    for (const auto& w : clients_)
      if (auto c = w.lock()) live.push_back(std::move(c));
  }
  for (const auto& c : live) c->offer(snapshot);
}

void StreamHub::closeAll() {
  std::vector<std::shared_ptr<StreamClient>> live;
  {
    std::lock_guard lock(mutex_);
    for (const auto& w : clients_)
      if (auto c = w.lock()) live.push_back(std::move(c));
    clients_.clear();
  }
  for (const auto& c : live) c->close();
}

std::size_t StreamHub::size() {
  std::lock_guard lock(mutex_);
  std::erase_if(clients_, [](const auto& w) { return w.expired(); });
  return clients_.size();
}

}  // namespace intent::server
