#pragma once
// The byte stream under one HTTP or WebSocket connection: plain TCP or TLS over TCP, chosen per
// listener at run time. One type for both, so HttpSession and WsSession have one code path:
// reads and writes go to the TLS layer when there is one, timeouts and socket options always to
// the TCP layer underneath. Beast's composed operations (http::async_read, websocket::stream)
// see an ordinary AsyncStream.

#include <utility>  // before Asio (Boost 1.74 + g++ 12, C++20)

#include <optional>

#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/ssl/context.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/ssl/ssl_stream.hpp>
#include <boost/beast/websocket/ssl.hpp>
#include <boost/beast/websocket/teardown.hpp>

namespace intent::server {

class SessionStream {
 public:
  using executor_type = boost::beast::tcp_stream::executor_type;
  using TlsStream = boost::beast::ssl_stream<boost::beast::tcp_stream>;

  // tls: the listener's server context, or null for plain TCP. The context outlives every stream.
  SessionStream(boost::asio::ip::tcp::socket&& socket, boost::asio::ssl::context* tls) {
    if (tls) tls_.emplace(std::move(socket), *tls);
    else plain_.emplace(std::move(socket));
  }

  bool isTls() const { return tls_.has_value(); }
  TlsStream& tls() { return *tls_; }  // only when isTls()

  boost::beast::tcp_stream& tcp() { return tls_ ? boost::beast::get_lowest_layer(*tls_) : *plain_; }
  boost::asio::ip::tcp::socket& socket() { return tcp().socket(); }
  void expires_after(std::chrono::steady_clock::duration d) { tcp().expires_after(d); }
  void expires_never() { tcp().expires_never(); }
  executor_type get_executor() { return tcp().get_executor(); }

  template <class MutableBuffers, class Handler>
  void async_read_some(const MutableBuffers& buffers, Handler&& handler) {
    if (tls_) tls_->async_read_some(buffers, std::forward<Handler>(handler));
    else plain_->async_read_some(buffers, std::forward<Handler>(handler));
  }

  template <class ConstBuffers, class Handler>
  void async_write_some(const ConstBuffers& buffers, Handler&& handler) {
    if (tls_) tls_->async_write_some(buffers, std::forward<Handler>(handler));
    else plain_->async_write_some(buffers, std::forward<Handler>(handler));
  }

 private:
  std::optional<boost::beast::tcp_stream> plain_;
  std::optional<TlsStream> tls_;
};

// Beast closes the socket under a failed or timed-out WebSocket through this (found by ADL).
inline void beast_close_socket(SessionStream& stream) { stream.tcp().close(); }

// WebSocket close for either layer (found by argument-dependent lookup from websocket::stream):
// TLS sends its close_notify first, TCP shuts the socket down.
inline void teardown(boost::beast::role_type role, SessionStream& stream, boost::beast::error_code& ec) {
  if (stream.isTls()) boost::beast::teardown(role, stream.tls(), ec);
  else boost::beast::websocket::teardown(role, stream.socket(), ec);
}

template <class Handler>
void async_teardown(boost::beast::role_type role, SessionStream& stream, Handler&& handler) {
  if (stream.isTls()) boost::beast::async_teardown(role, stream.tls(), std::forward<Handler>(handler));
  else boost::beast::websocket::async_teardown(role, stream.socket(), std::forward<Handler>(handler));
}

}  // namespace intent::server
