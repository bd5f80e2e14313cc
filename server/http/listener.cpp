#include "http/listener.h"

#include <boost/asio/post.hpp>
#include <boost/asio/strand.hpp>

namespace intent::server {

Listener::Listener(boost::asio::io_context& io, const boost::asio::ip::tcp::endpoint& endpoint, HttpContext& context)
    : io_(io), acceptor_(boost::asio::make_strand(io)), context_(context) {
  acceptor_.open(endpoint.protocol());
  acceptor_.set_option(boost::asio::socket_base::reuse_address(true));
  acceptor_.bind(endpoint);
  acceptor_.listen(boost::asio::socket_base::max_listen_connections);
}

void Listener::start() { doAccept(); }

void Listener::stop() {
  boost::asio::post(acceptor_.get_executor(), [self = shared_from_this()] {
    boost::system::error_code ignored;
    self->acceptor_.close(ignored);
  });
}

void Listener::doAccept() {
  acceptor_.async_accept(
      boost::asio::make_strand(io_),
      [self = shared_from_this()](const boost::system::error_code& ec, boost::asio::ip::tcp::socket socket) {
        if (ec == boost::asio::error::operation_aborted || !self->acceptor_.is_open()) return;
        if (!ec && self->context_.metrics.http_connections.load() >= self->context_.limits.max_connections) {
          boost::system::error_code ignored;
          socket.close(ignored);
          self->context_.log.warn("connection refused: " + std::to_string(self->context_.limits.max_connections) +
                                  " connections open");
        } else if (!ec) {
          boost::system::error_code ignored;
          socket.set_option(boost::asio::ip::tcp::no_delay(true), ignored);
          std::make_shared<HttpSession>(std::move(socket), self->context_)->run();
        } else {
          self->context_.log.warn("accept failed: " + ec.message());
        }
        self->doAccept();
      });
}

}  // namespace intent::server
