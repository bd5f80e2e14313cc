#include "intent/client/http_client.h"

#include <algorithm>
#include <cctype>
#include <stdexcept>

#include <boost/asio/connect.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>

namespace intent::client {

namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
using tcp = boost::asio::ip::tcp;

Endpoint parseUrl(const std::string& url) {
  const std::string scheme = "http://";
  if (url.rfind(scheme, 0) != 0) throw std::invalid_argument("URL must start with http://: " + url);
  std::string rest = url.substr(scheme.size());
  rest = rest.substr(0, rest.find('/'));
  Endpoint e;
  const auto colon = rest.rfind(':');
  if (colon == std::string::npos) {
    e.host = rest;
    e.port = "80";
  } else {
    e.host = rest.substr(0, colon);
    e.port = rest.substr(colon + 1);
  }
  if (e.host.size() > 1 && e.host.front() == '[') e.host = e.host.substr(1, e.host.size() - 2);
  if (e.host.empty() || e.port.empty()) throw std::invalid_argument("URL needs a host and port: " + url);
  return e;
}

namespace {

// Runs the io_context until done or the timeout; on timeout closes the stream (the pending
// operation then completes with an error) and throws.
template <typename Stream>
void runWithTimeout(boost::asio::io_context& io, Stream& stream, const bool& done, std::chrono::milliseconds timeout) {
  io.restart();
  io.run_for(timeout);
  if (!done) {
    beast::get_lowest_layer(stream).close();
    io.restart();
    io.run();
    throw boost::system::system_error(beast::error::timeout);
  }
}

void connectStream(boost::asio::io_context& io, beast::tcp_stream& stream, const Endpoint& endpoint,
                   std::chrono::milliseconds timeout) {
  tcp::resolver resolver(io);
  const auto results = resolver.resolve(endpoint.host, endpoint.port);
  stream.expires_after(timeout);
  stream.connect(results);
  stream.expires_never();
}

HttpResponse exchange(boost::asio::io_context& io, beast::tcp_stream& stream, const Endpoint& endpoint,
                      const HttpRequest& request) {
  http::request<http::string_body> req(http::string_to_verb(request.method), request.target, 11);
  req.set(http::field::host, endpoint.host);
  req.set(http::field::user_agent, "intent-client");
  for (const auto& [k, v] : request.headers) req.set(k, v);
  if (!request.body.empty() || request.method == "PUT" || request.method == "POST") {
    req.body() = request.body;
    if (req.find(http::field::content_type) == req.end()) req.set(http::field::content_type, "application/json");
  }
  req.prepare_payload();
  req.keep_alive(true);

  bool done = false;
  beast::error_code ec;
  beast::flat_buffer buffer;
  http::response_parser<http::string_body> parser;
  parser.body_limit(64 * 1024 * 1024);
  http::async_write(stream, req, [&](beast::error_code e, std::size_t) {
    if (e) {
      ec = e;
      done = true;
      return;
    }
    http::async_read(stream, buffer, parser, [&](beast::error_code e2, std::size_t) {
      ec = e2;
      done = true;
    });
  });
  runWithTimeout(io, stream, done, request.timeout);
  if (ec) throw boost::system::system_error(ec);
  auto res = parser.release();
  HttpResponse out;
  out.status = static_cast<int>(res.result_int());
  out.body = std::move(res.body());
  for (const auto& field : res) {
    std::string name(field.name_string());
    std::transform(name.begin(), name.end(), name.begin(), [](unsigned char c) { return std::tolower(c); });
    out.headers[name] = std::string(field.value());
  }
  return out;
}

}  // namespace

HttpResponse fetch(const Endpoint& endpoint, const HttpRequest& request) {
  boost::asio::io_context io;
  beast::tcp_stream stream(io);
  connectStream(io, stream, endpoint, request.timeout);
  HttpResponse r = exchange(io, stream, endpoint, request);
  beast::error_code ignored;
  stream.socket().shutdown(tcp::socket::shutdown_both, ignored);
  return r;
}

HttpConnection::HttpConnection(const Endpoint& endpoint) : stream_(io_) {
  connectStream(io_, stream_, endpoint, std::chrono::milliseconds(5000));
}

HttpConnection::~HttpConnection() {
  beast::error_code ignored;
  stream_.socket().shutdown(tcp::socket::shutdown_both, ignored);
}

HttpResponse HttpConnection::send(const HttpRequest& request) {
  Endpoint e;  // the Host header only
  return exchange(io_, stream_, e, request);
}

WsClient::WsClient(const Endpoint& endpoint, const std::string& target, int receive_buffer_bytes) : ws_(io_) {
  tcp::resolver resolver(io_);
  const auto results = resolver.resolve(endpoint.host, endpoint.port);
  auto& tcp_stream = beast::get_lowest_layer(ws_);
  if (receive_buffer_bytes > 0) {
    // Set before connecting (the window is negotiated then), on the one endpoint we try:
    // connect(results) would reopen the socket and lose the option.
    const tcp::endpoint target_endpoint = *results.begin();
    tcp_stream.socket().open(target_endpoint.protocol());
    tcp_stream.socket().set_option(boost::asio::socket_base::receive_buffer_size(receive_buffer_bytes));
    tcp_stream.socket().connect(target_endpoint);
  } else {
    tcp_stream.expires_after(std::chrono::seconds(5));
    tcp_stream.connect(results);
    tcp_stream.expires_never();
  }
  ws_.handshake(endpoint.host + ":" + endpoint.port, target);
}

WsClient::~WsClient() {
  if (closed_ || broken_) return;
  beast::error_code ec;
  beast::get_lowest_layer(ws_).expires_after(std::chrono::seconds(1));
  beast::get_lowest_layer(ws_).socket().close(ec);
}

std::optional<std::string> WsClient::read(std::chrono::milliseconds timeout) {
  if (closed_ || broken_) return std::nullopt;
  beast::flat_buffer buffer;
  bool done = false;
  beast::error_code ec;
  ws_.async_read(buffer, [&](beast::error_code e, std::size_t) {
    ec = e;
    done = true;
  });
  io_.restart();
  io_.run_for(timeout);
  if (!done) {
    // A websocket read cannot be abandoned half way: the stream is unusable after this.
    beast::get_lowest_layer(ws_).close();
    io_.restart();
    io_.run();
    broken_ = true;
    return std::nullopt;
  }
  if (ec) {
    closed_ = true;
    return std::nullopt;
  }
  return beast::buffers_to_string(buffer.data());
}

void WsClient::write(const std::string& text) {
  ws_.text(true);
  ws_.write(boost::asio::buffer(text));
}

}  // namespace intent::client
