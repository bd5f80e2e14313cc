#pragma once
// One WS /v1/stream client. Outgoing messages use a single pending slot: a snapshot that
// arrives while a write is in flight replaces any snapshot still waiting, so a slow reader
// gets the newest state when it catches up, never a growing queue. Incoming text messages are
// subscriptions (at most 4 KiB each).

#include <utility>  // before Asio (Boost 1.74 + g++ 12, C++20)

#include <chrono>
#include <deque>
#include <memory>
#include <optional>
#include <string>

#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/strand.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>

#include "http/compact_stream.h"
#include "http/session_stream.h"
#include "http/stream_hub.h"
#include "http/stream_options.h"
#include "intent/observability/log.h"
#include "intent/observability/metrics.h"

namespace intent::server {

class WsSession final : public StreamClient, public std::enable_shared_from_this<WsSession> {
 public:
  WsSession(SessionStream&& stream, StreamHub& hub, observability::ServerMetrics& metrics, observability::Log& log);
  ~WsSession() override;

  void start(boost::beast::http::request<boost::beast::http::string_body> request, SnapshotPtr first,
             StreamOptions options = {});
  void offer(const SnapshotPtr& snapshot) override;
  void close() override;

 private:
  void onAccept(const boost::beast::error_code& ec);
  void doRead();
  void onRead(const boost::beast::error_code& ec);
  void take(const SnapshotPtr& snapshot);
  void writeNext();
  // The snapshot in the client's encoding and subscription (http/stream_options.h).
  std::shared_ptr<const std::string> encode(const Snapshot& s);
  void onWrite(const boost::beast::error_code& ec);

  boost::beast::websocket::stream<SessionStream> ws_;
  StreamHub& hub_;
  observability::ServerMetrics& metrics_;
  observability::Log& log_;
  boost::beast::flat_buffer in_;
  SnapshotPtr pending_;                                     // the one waiting snapshot
  std::deque<std::shared_ptr<const std::string>> control_;  // replies to subscriptions, bounded
  std::shared_ptr<const std::string> in_flight_;
  std::size_t in_flight_bytes_ = 0;                                         // its payload, for the bytes-sent counter
  std::optional<std::chrono::steady_clock::time_point> in_flight_inputs_;   // a snapshot's, not a control message's
  std::optional<std::chrono::steady_clock::time_point> in_flight_arrived_;  // when its outside data arrived
  bool writing_ = false;
  bool open_ = false;
  bool counted_ = false;
  Subscription subscription_;
  StreamEncoding encoding_ = StreamEncoding::kJson;
  CompactStream compact_;  // what a compact client holds
  std::chrono::steady_clock::time_point last_sent_{};
  std::uint64_t last_tick_ = 0;
};

}  // namespace intent::server
