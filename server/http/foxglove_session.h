#pragma once
// One WS /v1/foxglove client (the Foxglove WebSocket protocol). On connect it gets serverInfo
// and the advertised channels; it subscribes and unsubscribes by channel id, and gets each
// tick's messages of the channels it subscribed to as binary message-data frames. Slow clients
// lose ticks, never the consistency of one: a tick is sent whole, and a tick arriving while
// one is being written replaces any tick still waiting (one pending slot, as WS /v1/stream).
// Requests are bounded (64 KiB a message, 1024 subscriptions); a bad one gets a status
// message naming the problem and the session carries on.

#include <utility>  // before Asio (Boost 1.74 + g++ 12, C++20)

#include <deque>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <boost/asio/ip/tcp.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>

#include "http/foxglove_hub.h"
#include "http/session_stream.h"
#include "intent/observability/log.h"

namespace intent::server {

class FoxgloveSession final : public FoxgloveClient, public std::enable_shared_from_this<FoxgloveSession> {
 public:
  FoxgloveSession(SessionStream&& stream, FoxgloveHub& hub, observability::Log& log);

  // The upgrade request must offer the subprotocol (http_session checks before handing over).
  void start(boost::beast::http::request<boost::beast::http::string_body> request);
  void offer(const FoxgloveTickPtr& tick) override;
  void close() override;

 private:
  // One binary frame to write: a subscription and one of the current tick's messages.
  struct Frame {
    std::uint32_t subscription;
    std::uint32_t channel;
    std::size_t message;
  };
  void onAccept(const boost::beast::error_code& ec);
  void doRead();
  void onRead(const boost::beast::error_code& ec);
  void handle(const std::string& text);
  void subscribe(std::uint32_t subscription, std::uint32_t channel);
  void status(FoxgloveStatus level, const std::string& message);
  void startTick(FoxgloveTickPtr tick);
  void writeNext();
  void writeText(std::shared_ptr<const std::string> text);
  void onWrite(const boost::beast::error_code& ec);

  boost::beast::websocket::stream<SessionStream> ws_;
  FoxgloveHub& hub_;
  observability::Log& log_;
  boost::beast::flat_buffer in_;
  std::map<std::uint32_t, std::uint32_t> subscriptions_;    // subscription id -> channel id
  std::deque<std::shared_ptr<const std::string>> control_;  // serverInfo, advertise, status; bounded
  std::deque<FoxgloveTickPtr> one_off_;                     // the site message for a new /intent/site subscription
  FoxgloveTickPtr pending_;                                 // the newest tick not yet started
  FoxgloveTickPtr current_;                                 // the tick being written
  std::vector<Frame> frames_;                               // current_'s frames, in order
  std::size_t next_frame_ = 0;
  std::shared_ptr<const std::string> in_flight_text_;
  MessageDataHeader header_{};
  bool writing_ = false;
  bool open_ = false;
};

}  // namespace intent::server
