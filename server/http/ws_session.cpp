#include "http/ws_session.h"

#include <boost/asio/post.hpp>

#include "intent/json/json_check.h"
#include "snapshot/snapshot_json.h"

namespace intent::server {

using namespace json_check;  // checks of untrusted JSON, naming the JSON Pointer

namespace beast = boost::beast;
namespace websocket = beast::websocket;

namespace {
constexpr std::size_t kMaxControlMessages = 4;
constexpr std::size_t kMaxIncomingBytes = 4096;
// Kernel send buffer per stream client: bounds what a stalled reader can pin in the kernel
// (the pending slot bounds the rest), and lets the slot take over after a few messages.
constexpr int kSendBufferBytes = 64 * 1024;
}  // namespace

WsSession::WsSession(SessionStream&& stream, StreamHub& hub, observability::ServerMetrics& metrics,
                     observability::Log& log)
    : ws_(std::move(stream)), hub_(hub), metrics_(metrics), log_(log) {}

WsSession::~WsSession() {
  if (counted_) metrics_.stream_clients.fetch_sub(1);
}

void WsSession::start(beast::http::request<beast::http::string_body> request, SnapshotPtr first,
                      StreamOptions options) {
  pending_ = std::move(first);  // a new client gets the current state at once
  encoding_ = options.encoding;
  subscription_ = std::move(options.subscription);
  ws_.set_option(websocket::stream_base::timeout::suggested(beast::role_type::server));
  ws_.read_message_max(kMaxIncomingBytes);
  ws_.auto_fragment(false);  // one frame per message: clients reassemble nothing
  beast::get_lowest_layer(ws_).expires_never();
  beast::error_code ignored;
  beast::get_lowest_layer(ws_).socket().set_option(boost::asio::socket_base::send_buffer_size(kSendBufferBytes),
                                                   ignored);
  ws_.async_accept(request, [self = shared_from_this()](const beast::error_code& ec) { self->onAccept(ec); });
}

void WsSession::onAccept(const beast::error_code& ec) {
  if (ec) return;
  if (!hub_.add(shared_from_this())) {
    ws_.async_close(websocket::close_reason(websocket::close_code::try_again_later, "too many stream clients"),
                    [self = shared_from_this()](const beast::error_code&) {});
    return;
  }
  open_ = true;
  counted_ = true;
  if (log_.enabled(observability::LogLevel::kDebug)) log_.debug("stream client connected");
  metrics_.stream_clients.fetch_add(1);
  metrics_.countResponse(101);
  doRead();
  writeNext();
}

void WsSession::offer(const SnapshotPtr& snapshot) {
  boost::asio::post(ws_.get_executor(), [self = shared_from_this(), snapshot] { self->take(snapshot); });
}

void WsSession::close() {
  boost::asio::post(ws_.get_executor(), [self = shared_from_this()] {
    if (!self->open_) return;
    self->open_ = false;
    self->ws_.async_close(websocket::close_code::going_away, [self](const beast::error_code&) {});
  });
}

void WsSession::take(const SnapshotPtr& snapshot) {
  if (!open_) return;
  if (pending_) metrics_.stream_messages_replaced.fetch_add(1);
  pending_ = snapshot;
  writeNext();
}

void WsSession::doRead() {
  ws_.async_read(in_, [self = shared_from_this()](const beast::error_code& ec, std::size_t) { self->onRead(ec); });
}

void WsSession::onRead(const beast::error_code& ec) {
  if (ec) {
    open_ = false;  // closed by the peer, too big a message, or shutdown
    return;
  }
  const std::string text = beast::buffers_to_string(in_.data());
  in_.consume(in_.size());
  nlohmann::json reply;
  const nlohmann::json doc = nlohmann::json::parse(text, nullptr, false);
  if (doc.is_discarded()) {
    reply = {{"type", "error"}, {"error", "malformed JSON"}, {"path", nullptr}};
  } else {
    try {
      subscription_ = parseSubscription(doc);
      reply = subscription_.toJson();
      reply["type"] = "subscribed";
      reply["encoding"] = encodingName(encoding_);
      last_sent_ = {};
      compact_.restart();
    } catch (const JsonError& e) {
      reply = {{"type", "error"}, {"error", e.reason()}, {"path", e.path()}};
    }
  }
  if (control_.size() >= kMaxControlMessages) control_.pop_front();
  control_.push_back(std::make_shared<const std::string>(reply.dump()));
  writeNext();
  doRead();
}

void WsSession::writeNext() {
  if (writing_ || !open_) return;
  if (!control_.empty()) {
    in_flight_ = control_.front();
    in_flight_inputs_.reset();
    in_flight_arrived_.reset();
    control_.pop_front();
  } else if (pending_) {
    SnapshotPtr s = std::move(pending_);
    pending_.reset();
    const auto now = std::chrono::steady_clock::now();
    // A client's rate: skip ticks until 1/rate has (almost) passed; 5 % slack keeps a 5 Hz
    // subscriber on every second tick of a 10 Hz pipeline instead of every third.
    if (subscription_.rate_hz > 0.0 && now - last_sent_ < std::chrono::duration<double>(0.95 / subscription_.rate_hz))
      return;
    if (s->tick == last_tick_) return;
    last_tick_ = s->tick;
    last_sent_ = now;
    in_flight_inputs_ = s->inputs_taken;
    in_flight_arrived_ = s->arrived;
    in_flight_ = encode(*s);
  } else {
    return;
  }
  writing_ = true;
  in_flight_bytes_ = in_flight_->size();
  ws_.text(encoding_ == StreamEncoding::kJson || in_flight_inputs_ == std::nullopt);  // control replies are JSON text
  ws_.async_write(boost::asio::buffer(*in_flight_),
                  [self = shared_from_this()](const beast::error_code& ec, std::size_t) { self->onWrite(ec); });
}

std::shared_ptr<const std::string> WsSession::encode(const Snapshot& s) {
  switch (encoding_) {
    case StreamEncoding::kCompact:
      return std::make_shared<const std::string>(compact_.next(s, subscription_));
    case StreamEncoding::kCbor: {
      const auto bytes = nlohmann::json::to_cbor(subscription_.filters() ? filtered(streamDocument(s), subscription_)
                                                                         : streamDocument(s));
      return std::make_shared<const std::string>(bytes.begin(), bytes.end());
    }
    case StreamEncoding::kJson:
      break;
  }
  return subscription_.filters()
             ? std::make_shared<const std::string>(filtered(streamDocument(s), subscription_).dump())
             : s.stream_json;
}

void WsSession::onWrite(const beast::error_code& ec) {
  writing_ = false;
  in_flight_.reset();  // in_flight_inputs_ stays until the next write: read below
  if (ec) {
    open_ = false;
    return;
  }
  metrics_.stream_messages_sent.fetch_add(1);
  metrics_.stream_bytes_sent.fetch_add(in_flight_bytes_);
  const auto now = std::chrono::steady_clock::now();
  if (in_flight_inputs_)
    metrics_.stream_latency.add(std::chrono::duration<double, std::milli>(now - *in_flight_inputs_).count());
  if (in_flight_arrived_)
    metrics_.arrival_stream_latency.add(std::chrono::duration<double, std::milli>(now - *in_flight_arrived_).count());
  writeNext();
}

}  // namespace intent::server
