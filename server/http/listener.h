#pragma once
// Accepts TCP connections on one address and starts an HttpSession, each on its own strand.

#include <utility>  // before Asio (Boost 1.74 + g++ 12, C++20)

#include <memory>

#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>

#include "http/http_session.h"

namespace intent::server {

class Listener : public std::enable_shared_from_this<Listener> {
 public:
  // Throws boost::system::system_error when the address cannot be bound.
  Listener(boost::asio::io_context& io, const boost::asio::ip::tcp::endpoint& endpoint, HttpContext& context);
  void start();
  void stop();  // thread-safe
  boost::asio::ip::tcp::endpoint endpoint() const { return acceptor_.local_endpoint(); }

 private:
  void doAccept();

  boost::asio::io_context& io_;
  boost::asio::ip::tcp::acceptor acceptor_;
  HttpContext& context_;
};

}  // namespace intent::server
