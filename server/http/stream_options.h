#pragma once
// How a WS /v1/stream client wants its feed, chosen when it connects, by query parameters:
//
//   /v1/stream?encoding=compact&fields=position,goals&region=0,0,20,10&rate_hz=2&agents=p3,p7
//
//   encoding  json (default): the whole snapshot's JSON text, as GET /v1/agents plus tracks and
//             cameras; cbor: the same document as CBOR (binary messages); compact: CBOR deltas at
//             fixed resolutions (http/compact_stream.h)
//   agents, fields, rate_hz, region (x0,y0,x1,y1)   the subscription (http/subscription.h), which
//             a subscription message may replace later; the encoding stays for the connection
//
// A bad parameter is refused before the upgrade with 400 and a JSON body naming it.

#include <string_view>

#include "http/subscription.h"

namespace intent::server {

enum class StreamEncoding { kJson, kCbor, kCompact };

struct StreamOptions {
  StreamEncoding encoding = StreamEncoding::kJson;
  Subscription subscription;
};

// The request target's query. Throws JsonError whose path names the parameter ("?fields", or
// the subscription's pointer such as "/fields/1").
StreamOptions parseStreamQuery(std::string_view target);
const char* encodingName(StreamEncoding e);

}  // namespace intent::server
