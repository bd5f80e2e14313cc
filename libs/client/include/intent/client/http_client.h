#pragma once
// A small blocking HTTP/1.1 and WebSocket client over Beast, for intentctl and the tests.
// Every call has a timeout, so a server that stops answering cannot hang the caller.

#include <utility>  // before Asio (Boost 1.74 + g++ 12, C++20)

#include <chrono>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include <boost/asio/io_context.hpp>
#include <boost/beast/core/tcp_stream.hpp>
#include <boost/beast/websocket/stream.hpp>

namespace intent::client {

struct Endpoint {
  std::string host = "127.0.0.1";
  std::string port = "8080";
};

// "http://host:port[/...]" -> host and port; std::invalid_argument otherwise.
Endpoint parseUrl(const std::string& url);

struct HttpResponse {
  int status = 0;
  std::string body;
  std::map<std::string, std::string> headers;  // lower-case names
};

struct HttpRequest {
  std::string method = "GET";
  std::string target = "/";
  std::string body;
  std::map<std::string, std::string> headers;
  std::chrono::milliseconds timeout{5000};
};

// Throws boost::system::system_error on connection failures or a timeout.
HttpResponse fetch(const Endpoint& endpoint, const HttpRequest& request);

// A connection kept alive across requests (for load and many-clients tests).
class HttpConnection {
 public:
  explicit HttpConnection(const Endpoint& endpoint);
  ~HttpConnection();
  HttpResponse send(const HttpRequest& request);

 private:
  boost::asio::io_context io_;
  boost::beast::tcp_stream stream_;
};

class WsClient {
 public:
  // Connects and upgrades; throws on failure. receive_buffer_bytes > 0 shrinks the socket's
  // receive buffer first (a deliberately slow reader in tests).
  WsClient(const Endpoint& endpoint, const std::string& target = "/v1/stream", int receive_buffer_bytes = 0);
  ~WsClient();
  // The next text message, or nullopt after the timeout or when the server closed.
  std::optional<std::string> read(std::chrono::milliseconds timeout);
  void write(const std::string& text);
  bool closedByServer() const { return closed_; }

 private:
  boost::asio::io_context io_;
  boost::beast::websocket::stream<boost::beast::tcp_stream> ws_;
  bool closed_ = false;
  bool broken_ = false;
};

}  // namespace intent::client
