#include "http/foxglove_session.h"

#include <array>

#include <boost/asio/post.hpp>

#include "intent/json/json_check.h"

namespace intent::server {

using namespace json_check;  // checks of untrusted JSON, naming the JSON Pointer

namespace beast = boost::beast;
namespace websocket = beast::websocket;

namespace {
constexpr std::size_t kMaxIncomingBytes = 64 * 1024;
constexpr std::size_t kMaxStatusMessages = 8;  // replies waiting; older ones are dropped
constexpr std::size_t kMaxSubscriptions = 1024;
constexpr std::size_t kMaxOneOff = 4;
constexpr int kSendBufferBytes = 256 * 1024;  // a tick of every channel is tens of kB
}  // namespace

FoxgloveSession::FoxgloveSession(SessionStream&& stream, FoxgloveHub& hub, observability::Log& log)
    : ws_(std::move(stream)), hub_(hub), log_(log) {}

void FoxgloveSession::start(beast::http::request<beast::http::string_body> request) {
  ws_.set_option(websocket::stream_base::timeout::suggested(beast::role_type::server));
  ws_.set_option(websocket::stream_base::decorator([](websocket::response_type& res) {
    res.set(beast::http::field::server, "intentd");
    res.set(beast::http::field::sec_websocket_protocol, kFoxgloveSubprotocol);
  }));
  ws_.read_message_max(kMaxIncomingBytes);
  ws_.auto_fragment(false);
  beast::get_lowest_layer(ws_).expires_never();
  beast::error_code ignored;
  beast::get_lowest_layer(ws_).socket().set_option(boost::asio::socket_base::send_buffer_size(kSendBufferBytes),
                                                   ignored);
  ws_.async_accept(request, [self = shared_from_this()](const beast::error_code& ec) { self->onAccept(ec); });
}

void FoxgloveSession::onAccept(const beast::error_code& ec) {
  if (ec) return;
  if (!hub_.add(shared_from_this())) {
    ws_.async_close(websocket::close_reason(websocket::close_code::try_again_later, "too many Foxglove clients"),
                    [self = shared_from_this()](const beast::error_code&) {});
    return;
  }
  open_ = true;
  if (log_.enabled(observability::LogLevel::kDebug)) log_.debug("Foxglove client connected");
  control_.push_back(std::make_shared<const std::string>(hub_.serverInfo()));
  control_.push_back(std::make_shared<const std::string>(hub_.advertise()));
  doRead();
  writeNext();
}

void FoxgloveSession::offer(const FoxgloveTickPtr& tick) {
  boost::asio::post(ws_.get_executor(), [self = shared_from_this(), tick] {
    if (!self->open_) return;
    if (self->pending_) self->hub_.counters().ticks_replaced.fetch_add(1);
    self->pending_ = tick;
    self->writeNext();
  });
}

void FoxgloveSession::close() {
  boost::asio::post(ws_.get_executor(), [self = shared_from_this()] {
    if (!self->open_) return;
    self->open_ = false;
    self->ws_.async_close(websocket::close_code::going_away, [self](const beast::error_code&) {});
  });
}

void FoxgloveSession::doRead() {
  ws_.async_read(in_, [self = shared_from_this()](const beast::error_code& ec, std::size_t) { self->onRead(ec); });
}

void FoxgloveSession::onRead(const beast::error_code& ec) {
  if (ec) {
    open_ = false;  // closed by the peer, too big a message, or shutdown
    return;
  }
  const bool binary = ws_.got_binary();
  const std::string text = beast::buffers_to_string(in_.data());
  in_.consume(in_.size());
  if (binary) status(FoxgloveStatus::kError, "binary client messages (publish, service calls) are not served");
  else handle(text);
  writeNext();
  doRead();
}

void FoxgloveSession::handle(const std::string& text) {
  const nlohmann::json doc = nlohmann::json::parse(text, nullptr, false);
  if (doc.is_discarded()) return status(FoxgloveStatus::kError, "malformed JSON");
  try {
    const FoxgloveRequest r = parseFoxgloveRequest(doc);
    for (const auto& [subscription, channel] : r.subscriptions) subscribe(subscription, channel);
    for (const auto id : r.subscription_ids)
      if (subscriptions_.erase(id) == 0) status(FoxgloveStatus::kWarning, "no subscription " + std::to_string(id));
  } catch (const JsonError& e) {
    status(FoxgloveStatus::kError, e.what());
  }
}

void FoxgloveSession::subscribe(std::uint32_t subscription, std::uint32_t channel) {
  if (!hub_.hasChannel(channel))
    return status(FoxgloveStatus::kError, "channel " + std::to_string(channel) + " is not advertised");
  if (subscriptions_.count(subscription))
    return status(FoxgloveStatus::kError, "subscription " + std::to_string(subscription) + " is already in use");
  if (subscriptions_.size() >= kMaxSubscriptions)
    return status(FoxgloveStatus::kError, "at most " + std::to_string(kMaxSubscriptions) + " subscriptions");
  subscriptions_[subscription] = channel;
  // The site is published once per session: a subscriber gets it now.
  const auto site = hub_.siteTick();
  if (channel == site->messages.front().channel && one_off_.size() < kMaxOneOff) one_off_.push_back(site);
}

void FoxgloveSession::status(FoxgloveStatus level, const std::string& message) {
  // Bounded: when replies pile up unread, the newest waiting one gives way (serverInfo and
  // advertise, queued first, always go out).
  if (control_.size() >= kMaxStatusMessages) control_.pop_back();
  control_.push_back(std::make_shared<const std::string>(statusMessage(level, message).dump()));
}

void FoxgloveSession::startTick(FoxgloveTickPtr tick) {
  current_ = std::move(tick);
  frames_.clear();
  next_frame_ = 0;
  for (std::size_t i = 0; i < current_->messages.size(); ++i)
    for (const auto& [subscription, channel] : subscriptions_)
      if (channel == current_->messages[i].channel) frames_.push_back({subscription, channel, i});
}

void FoxgloveSession::writeNext() {
  if (writing_ || !open_) return;
  if (!control_.empty()) {
    auto text = std::move(control_.front());
    control_.pop_front();
    return writeText(std::move(text));
  }
  while (true) {
    // A frame of the tick under way whose subscription still stands.
    while (current_ && next_frame_ < frames_.size()) {
      const Frame f = frames_[next_frame_++];
      const auto it = subscriptions_.find(f.subscription);
      if (it == subscriptions_.end() || it->second != f.channel) continue;  // unsubscribed meanwhile
      header_ = messageDataHeader(f.subscription, current_->timestamp_ns);
      const std::string& payload = current_->messages[f.message].payload;
      writing_ = true;
      ws_.binary(true);
      const std::array<boost::asio::const_buffer, 2> buffers{boost::asio::buffer(header_),
                                                             boost::asio::buffer(payload)};
      ws_.async_write(buffers,
                      [self = shared_from_this()](const beast::error_code& ec, std::size_t) { self->onWrite(ec); });
      return;
    }
    current_.reset();
    if (!one_off_.empty()) {
      startTick(std::move(one_off_.front()));
      one_off_.pop_front();
    } else if (pending_) {
      startTick(std::move(pending_));
      pending_.reset();
    } else {
      return;
    }
  }
}

void FoxgloveSession::writeText(std::shared_ptr<const std::string> text) {
  in_flight_text_ = std::move(text);
  writing_ = true;
  ws_.text(true);
  ws_.async_write(boost::asio::buffer(*in_flight_text_),
                  [self = shared_from_this()](const beast::error_code& ec, std::size_t) { self->onWrite(ec); });
}

void FoxgloveSession::onWrite(const beast::error_code& ec) {
  writing_ = false;
  in_flight_text_.reset();
  if (ec) {
    open_ = false;
    return;
  }
  hub_.counters().messages_sent.fetch_add(1);
  writeNext();
}

}  // namespace intent::server
