#pragma once
// The set of connected WS /v1/stream clients. The pipeline thread hands every new snapshot to
// broadcast(), which only offers it to each client (a post to the client's strand): it never
// writes, waits or allocates per byte, so no client can slow the pipeline or the others.

#include <cstddef>
#include <memory>
#include <mutex>
#include <vector>

#include "snapshot/snapshot.h"

namespace intent::server {

class StreamClient {
 public:
  virtual ~StreamClient() = default;
  // Thread-safe; replaces whatever the client had not yet started sending.
  virtual void offer(const SnapshotPtr& snapshot) = 0;
  virtual void close() = 0;  // thread-safe: ends the session (server shutdown)
};

class StreamHub {
 public:
  explicit StreamHub(std::size_t max_clients) : max_clients_(max_clients) {}

  bool add(const std::shared_ptr<StreamClient>& client);  // false when full
  void broadcast(const SnapshotPtr& snapshot);
  void closeAll();
  std::size_t size();

 private:
  std::size_t max_clients_;
  std::mutex mutex_;
  std::vector<std::weak_ptr<StreamClient>> clients_;
};

}  // namespace intent::server
