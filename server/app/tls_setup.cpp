#include "app/tls_setup.h"

#include <openssl/err.h>
#include <openssl/ssl.h>

#include <stdexcept>
#include <string>

#include "app/service.h"

namespace intent::server {

namespace ssl = boost::asio::ssl;

namespace {

std::string openSslReason(const boost::system::system_error& e) {
  // Asio's message is OpenSSL's reason ("no such file", "key values mismatch"), which is what a
  // user needs next to the file's name.
  return e.code().message();
}

}  // namespace

std::unique_ptr<ssl::context> serverTlsContext(const ServiceOptions& options) {
  if (!options.tls_cert && !options.tls_key) return nullptr;
  if (!options.tls_cert || !options.tls_key) throw std::runtime_error("TLS needs both --tls-cert and --tls-key");
  auto context = std::make_unique<ssl::context>(ssl::context::tls_server);
  context->set_options(ssl::context::default_workarounds | ssl::context::no_sslv2 | ssl::context::no_sslv3 |
                       ssl::context::no_tlsv1 | ssl::context::no_tlsv1_1 | ssl::context::single_dh_use);
  try {
    context->use_certificate_chain_file(*options.tls_cert);
  } catch (const boost::system::system_error& e) {
    throw std::runtime_error("cannot use TLS certificate " + *options.tls_cert + ": " + openSslReason(e));
  }
  try {
    context->use_private_key_file(*options.tls_key, ssl::context::pem);
  } catch (const boost::system::system_error& e) {
    throw std::runtime_error("cannot use TLS key " + *options.tls_key + ": " + openSslReason(e));
  }
  if (SSL_CTX_check_private_key(context->native_handle()) != 1)
    throw std::runtime_error("TLS key " + *options.tls_key + " does not match certificate " + *options.tls_cert);
  return context;
}

void warnIfExposed(const boost::asio::ip::address& bound, bool tls, observability::Log& log) {
  if (tls || bound.is_loopback()) return;
  log.warn("serving plain HTTP on " + bound.to_string() +
           ", beyond loopback: the bearer token and all data cross the network in clear; use --tls-cert and "
           "--tls-key");
}

}  // namespace intent::server
