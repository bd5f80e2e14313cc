#pragma once
// One HTTP/1.1 connection: reads requests (bounded header and body), answers through Api,
// keeps the connection alive as the client asks, and hands a WS /v1/stream upgrade over to a
// WsSession. Bad input is answered (400/413/...), never thrown out of the session.

#include <utility>  // before Asio (Boost 1.74 + g++ 12, C++20)

#include <array>
#include <memory>
#include <optional>

#include <boost/asio/ip/tcp.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>

#include "http/api.h"
#include "http/session_stream.h"
#include "http/stream_hub.h"
#include "intent/observability/log.h"
#include "intent/observability/metrics.h"
#include "site/http_limits.h"

namespace intent::server {

class FoxgloveHub;

struct HttpContext {
  const Api& api;
  StreamHub& hub;
  observability::ServerMetrics& metrics;
  observability::Log& log;
  const PipelineRunner& runner;
  HttpLimits limits;
  boost::asio::ssl::context* tls = nullptr;  // set: every connection is TLS (HTTPS, WSS)
  FoxgloveHub* foxglove = nullptr;           // WS /v1/foxglove; null: not served
};

class HttpSession : public std::enable_shared_from_this<HttpSession> {
 public:
  HttpSession(boost::asio::ip::tcp::socket&& socket, HttpContext& context);
  ~HttpSession();
  void run();

 private:
  void doRead();
  void readRequest();
  void onRead(const boost::beast::error_code& ec);
  void startFoxglove(boost::beast::http::request<boost::beast::http::string_body>&& request);
  void send(Reply reply, bool keep_alive, bool head);
  void onWrite(const boost::beast::error_code& ec, bool close);
  void drain();

  SessionStream stream_;
  HttpContext& context_;
  boost::beast::flat_buffer buffer_;
  std::optional<boost::beast::http::request_parser<boost::beast::http::string_body>> parser_;
  unsigned version_ = 11;
  Reply reply_;  // alive until its write completes (the body may be a snapshot's string)
  std::shared_ptr<void> response_;
  std::array<char, 4096> discard_{};
};

}  // namespace intent::server
