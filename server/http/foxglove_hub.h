#pragma once
// The live session on the Foxglove WebSocket protocol (WS /v1/foxglove): the channels it
// advertises (the recording's, recording/session_channels.h) and the connected clients. The
// pipeline thread hands each tick over (onTick), the DDS bridge each command (onCommand): they
// only copy the values and post them; encoding happens once per tick on an I/O thread (a
// strand, in tick order), and every client is offered the encoded tick. With no client
// connected nothing is copied or encoded. At most kMaxEncodesWaiting ticks wait to be encoded;
// more are dropped and counted (the I/O threads are behind), so memory stays bounded.

#include <utility>  // before Asio (Boost 1.74 + g++ 12, C++20)

#include <atomic>
#include <chrono>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include <boost/asio/io_context.hpp>
#include <boost/asio/strand.hpp>

#include "cameras/frames_camera.h"
#include "http/foxglove_protocol.h"
#include "intent/observability/log.h"
#include "pipeline/tick_inputs.h"
#include "recording/session_messages.h"
#include "robots/robot_command.h"
#include "site/site_config.h"
#include "snapshot/snapshot.h"

namespace intent::server {

// One tick's (or one command's) messages, encoded once and shared by every client.
struct FoxgloveTick {
  struct Message {
    std::uint32_t channel = 0;
    std::string payload;
  };
  std::uint64_t timestamp_ns = 0;  // the tick's site time: the frames' receive timestamp
  std::vector<Message> messages;
  // As Snapshot's: when the tick took its inputs / its outside data arrived (server clock).
  std::optional<std::chrono::steady_clock::time_point> inputs_taken, arrived;
};
using FoxgloveTickPtr = std::shared_ptr<const FoxgloveTick>;

class FoxgloveClient {
 public:
  virtual ~FoxgloveClient() = default;
  virtual void offer(const FoxgloveTickPtr& tick) = 0;  // thread-safe
  virtual void close() = 0;                             // thread-safe (server shutdown)
};

struct FoxgloveCounters {
  std::atomic<std::uint64_t> ticks_encoded{0};
  std::atomic<std::uint64_t> ticks_dropped_encoding{0};  // the encode queue was full
  std::atomic<std::uint64_t> ticks_replaced{0};          // a client's pending tick replaced by a newer one
  std::atomic<std::uint64_t> messages_sent{0};
};

class FoxgloveHub {
 public:
  static constexpr std::size_t kMaxEncodesWaiting = 8;

  FoxgloveHub(const SiteConfig& site, boost::asio::io_context& io, std::size_t max_clients, observability::Log& log);

  std::uint32_t channelId(const std::string& topic) const;  // 0 when not advertised
  bool hasChannel(std::uint32_t id) const { return id >= 1 && id <= channels_.size(); }
  // Sent once to each client as it connects (serialised once here).
  const std::string& serverInfo() const { return server_info_; }
  const std::string& advertise() const { return advertise_; }
  // /intent/site, offered to a client when it subscribes to that channel (the site is sent once
  // per session, as in a recording).
  FoxgloveTickPtr siteTick() const { return site_tick_; }

  bool add(const std::shared_ptr<FoxgloveClient>& client);  // false when full
  void closeAll();
  std::size_t size();

  // Pipeline thread, after every tick; inputs null for a plain replay (no inputs of its own).
  void onTick(const TickInputs* inputs, const SnapshotPtr& snapshot, const std::vector<CameraImage>& images,
              const std::vector<RobotCommand>& commands);
  void onCommand(const RobotCommand& command);  // any thread

  FoxgloveCounters& counters() { return counters_; }
  // "Foxglove: N ticks encoded, ..." for the log at shutdown; "" when no tick was ever encoded.
  std::string summary() const;

 private:
  struct Work {
    std::optional<TickInputs> inputs;
    SnapshotPtr snapshot;
    std::vector<CameraImage> images;
    std::vector<RobotCommand> commands;
    double stamp_s = 0.0;
  };
  void post(std::shared_ptr<Work> work);
  void encodeAndOffer(const Work& work);  // on strand_
  std::vector<std::shared_ptr<FoxgloveClient>> live();

  std::vector<FoxgloveChannel> channels_;
  std::string server_info_, advertise_;
  FoxgloveTickPtr site_tick_;
  boost::asio::strand<boost::asio::io_context::executor_type> strand_;
  recording::SessionEncoder encoder_;  // strand_ only
  std::atomic<std::size_t> encodes_waiting_{0};
  std::atomic<std::size_t> client_count_{0};
  std::atomic<double> last_stamp_s_{0.0};  // the latest tick's, for DDS commands between ticks
  FoxgloveCounters counters_;

  std::size_t max_clients_;
  observability::Log& log_;
  std::mutex mutex_;
  std::vector<std::weak_ptr<FoxgloveClient>> clients_;
};

}  // namespace intent::server
