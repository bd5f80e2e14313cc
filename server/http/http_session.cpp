#include "http/http_session.h"

#include <boost/beast/http/span_body.hpp>
#include <boost/beast/websocket/rfc6455.hpp>

#include "http/foxglove_session.h"
#include "http/ws_session.h"

namespace intent::server {

namespace beast = boost::beast;
namespace http = beast::http;

HttpSession::HttpSession(boost::asio::ip::tcp::socket&& socket, HttpContext& context)
    : stream_(std::move(socket), context.tls), context_(context) {
  context_.metrics.http_connections.fetch_add(1);
}

HttpSession::~HttpSession() { context_.metrics.http_connections.fetch_sub(1); }

void HttpSession::run() {
  boost::asio::dispatch(stream_.get_executor(), [self = shared_from_this()] {
    if (!self->stream_.isTls()) return self->doRead();
    // The handshake is part of the first request: it gets the request timeout, not the idle one.
    self->stream_.expires_after(self->context_.limits.request_timeout);
    self->stream_.tls().async_handshake(boost::asio::ssl::stream_base::server, [self](const beast::error_code& ec) {
      if (ec && self->context_.log.enabled(observability::LogLevel::kDebug))
        self->context_.log.debug("TLS handshake failed: " + ec.message());
      if (!ec) self->doRead();
    });
  });
}

void HttpSession::doRead() {
  parser_.emplace();
  parser_->body_limit(context_.limits.body_bytes);
  parser_->header_limit(static_cast<std::uint32_t>(context_.limits.header_bytes));
  if (buffer_.size() > 0) return readRequest();  // a pipelined request is already here
  // Idle until a request's first byte arrives; from then on the request timeout runs.
  stream_.expires_after(context_.limits.idle_timeout);
  stream_.async_read_some(buffer_.prepare(1024),
                          [self = shared_from_this()](const beast::error_code& ec, std::size_t n) {
                            if (ec) return self->onRead(ec);
                            self->buffer_.commit(n);
                            self->readRequest();
                          });
}

void HttpSession::readRequest() {
  stream_.expires_after(context_.limits.request_timeout);
  http::async_read(stream_, buffer_, *parser_,
                   [self = shared_from_this()](const beast::error_code& ec, std::size_t) { self->onRead(ec); });
}

void HttpSession::onRead(const beast::error_code& ec) {
  if (ec == http::error::end_of_stream || ec == boost::asio::error::operation_aborted || ec == beast::error::timeout ||
      ec == boost::asio::error::connection_reset || ec == boost::asio::error::eof ||
      ec == boost::asio::ssl::error::stream_truncated) {
    beast::error_code ignored;
    stream_.socket().shutdown(boost::asio::ip::tcp::socket::shutdown_send, ignored);
    return;
  }
  if (ec == http::error::body_limit) {
    send(errorReply(413, "request body over " + std::to_string(context_.limits.body_bytes) + " bytes"), false, false);
    return;
  }
  if (ec == http::error::header_limit) {
    send(errorReply(431, "request headers too large"), false, false);
    return;
  }
  if (ec) {
    // Anything else is a request we cannot even parse: say so and close.
    send(errorReply(400, std::string("malformed HTTP request: ") + ec.message()), false, false);
    return;
  }

  auto request = parser_->release();
  version_ = request.version();
  if (beast::websocket::is_upgrade(request)) {
    const std::string_view target(request.target().data(), request.target().size());
    if (target == "/v1/foxglove" && context_.foxglove) return startFoxglove(std::move(request));
    if (target.substr(0, target.find('?')) != "/v1/stream") {
      send(errorReply(404, "WebSocket upgrades are served on /v1/stream and /v1/foxglove only"), false, false);
      return;
    }
    StreamOptions options;
    try {
      options = parseStreamQuery(target);  // the client's encoding and subscription
    } catch (const json_check::JsonError& e) {
      send(fromJsonError(e), false, false);
      return;
    }
    stream_.expires_never();
    auto ws = std::make_shared<WsSession>(std::move(stream_), context_.hub, context_.metrics, context_.log);
    ws->start(std::move(request), context_.runner.latest(), std::move(options));
    return;
  }

  const auto header = [&](http::field f) {
    const auto it = request.find(f);
    return it == request.end() ? std::string_view{} : std::string_view(it->value().data(), it->value().size());
  };
  ApiRequest api_request{std::string_view(request.method_string().data(), request.method_string().size()),
                         std::string_view(request.target().data(), request.target().size()),
                         header(http::field::authorization), header(http::field::content_type), request.body()};
  Reply reply;
  try {
    reply = context_.api.handle(api_request);
  } catch (const std::exception& e) {
    context_.log.error(std::string("request failed: ") + e.what());
    reply = errorReply(500, "internal error");
  }
  if (reply.status >= 500)
    context_.log.error("answered " + std::to_string(reply.status) + " to " + std::string(api_request.method) + " " +
                       std::string(api_request.target));
  else if (context_.log.enabled(observability::LogLevel::kDebug))
    context_.log.debug(std::string(api_request.method) + " " + std::string(api_request.target) + " -> " +
                       std::to_string(reply.status));
  send(std::move(reply), request.keep_alive(), request.method() == http::verb::head);
}

void HttpSession::startFoxglove(http::request<http::string_body>&& request) {
  const auto offered = request.find(http::field::sec_websocket_protocol);
  if (offered == request.end() ||
      !offersFoxgloveSubprotocol(std::string_view(offered->value().data(), offered->value().size()))) {
    send(errorReply(400, std::string("WS /v1/foxglove needs Sec-WebSocket-Protocol: ") + kFoxgloveSubprotocol), false,
         false);
    return;
  }
  stream_.expires_never();
  auto session = std::make_shared<FoxgloveSession>(std::move(stream_), *context_.foxglove, context_.log);
  session->start(std::move(request));
}

void HttpSession::send(Reply reply, bool keep_alive, bool head) {
  context_.metrics.countResponse(reply.status);
  reply_ = std::move(reply);
  if (!reply_.body) reply_.body = std::make_shared<const std::string>();
  auto res =
      std::make_shared<http::response<http::span_body<const char>>>(static_cast<http::status>(reply_.status), version_);
  res->set(http::field::server, "intentd");
  res->set(http::field::content_type, reply_.content_type);
  res->set(http::field::cache_control, "no-store");
  for (const auto& [name, value] : reply_.headers) res->set(name, value);
  res->keep_alive(keep_alive);
  res->body() = beast::span<const char>(reply_.body->data(), reply_.body->size());
  res->prepare_payload();
  if (head) res->body() = beast::span<const char>(reply_.body->data(), 0);  // Content-Length stays
  response_ = res;
  const bool close = !keep_alive;
  http::async_write(stream_, *res, [self = shared_from_this(), close](const beast::error_code& ec, std::size_t) {
    self->onWrite(ec, close);
  });
}

void HttpSession::onWrite(const beast::error_code& ec, bool close) {
  response_.reset();
  reply_ = {};
  if (ec) return;
  if (close && stream_.isTls()) {
    // close_notify first, so the client can tell our close from a truncation; a peer that never
    // answers it is cut off after a second.
    stream_.expires_after(std::chrono::seconds(1));
    stream_.tls().async_shutdown([self = shared_from_this()](const beast::error_code&) {});
    return;
  }
  if (close) {
    beast::error_code ignored;
    stream_.socket().shutdown(boost::asio::ip::tcp::socket::shutdown_send, ignored);
    drain();
    return;
  }
  doRead();
}

void HttpSession::drain() {
  // Lingering close: a client still sending a body we refused (413) would get a reset, and could
  // lose our answer with it, if we closed with its bytes unread. Discard them for up to a second.
  stream_.expires_after(std::chrono::seconds(1));
  stream_.async_read_some(boost::asio::buffer(discard_),
                          [self = shared_from_this()](const beast::error_code& ec, std::size_t) {
                            if (!ec) self->drain();
                          });
}

}  // namespace intent::server
