#pragma once
// intentd's TLS: the server context from --tls-cert/--tls-key, and the warning for a listener
// that leaves the machine in clear text.

#include <utility>  // before Asio (Boost 1.74 + g++ 12, C++20)

#include <memory>

#include <boost/asio/ip/address.hpp>
#include <boost/asio/ssl/context.hpp>

#include "intent/observability/log.h"

namespace intent::server {

struct ServiceOptions;

// Null without --tls-cert/--tls-key. TLS 1.2 or newer. Throws std::runtime_error naming the file
// when a certificate or key cannot be read, or the key does not match the certificate; and when
// only one of the two is given.
std::unique_ptr<boost::asio::ssl::context> serverTlsContext(const ServiceOptions& options);

// Logs a warning when a plain-HTTP listener is bound to anything but a loopback address: the
// bearer token would cross the network in clear.
void warnIfExposed(const boost::asio::ip::address& bound, bool tls, observability::Log& log);

}  // namespace intent::server
