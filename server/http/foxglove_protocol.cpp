#include "http/foxglove_protocol.h"

#include "intent/json/json_check.h"

namespace intent::server {

using namespace json_check;  // checks of untrusted JSON, naming the JSON Pointer

namespace {

constexpr std::size_t kMaxSubscriptionsPerRequest = 1024;

std::uint32_t id(const nlohmann::json& j, const std::string& path) {
  return static_cast<std::uint32_t>(integer(j, path, 0, 0xffffffffLL));
}

}  // namespace

bool offersFoxgloveSubprotocol(std::string_view header) {
  while (!header.empty()) {
    const std::size_t comma = header.find(',');
    std::string_view token = header.substr(0, comma);
    while (!token.empty() && (token.front() == ' ' || token.front() == '\t')) token.remove_prefix(1);
    while (!token.empty() && (token.back() == ' ' || token.back() == '\t')) token.remove_suffix(1);
    if (token == kFoxgloveSubprotocol) return true;
    if (comma == std::string_view::npos) break;
    header.remove_prefix(comma + 1);
  }
  return false;
}

std::string base64(std::string_view bytes) {
  static constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const std::uint32_t v =
        (std::uint8_t(bytes[i]) << 16) | (std::uint8_t(bytes[i + 1]) << 8) | std::uint8_t(bytes[i + 2]);
    for (int shift : {18, 12, 6, 0}) out.push_back(kAlphabet[(v >> shift) & 63]);
  }
  if (i < bytes.size()) {
    const bool two = i + 1 < bytes.size();
    const std::uint32_t v = (std::uint8_t(bytes[i]) << 16) | (two ? std::uint8_t(bytes[i + 1]) << 8 : 0);
    out.push_back(kAlphabet[(v >> 18) & 63]);
    out.push_back(kAlphabet[(v >> 12) & 63]);
    out.push_back(two ? kAlphabet[(v >> 6) & 63] : '=');
    out.push_back('=');
  }
  return out;
}

std::vector<FoxgloveChannel> foxgloveChannels(const std::vector<recording::SessionChannel>& channels) {
  std::vector<FoxgloveChannel> out;
  for (const auto& c : channels) out.push_back({static_cast<std::uint32_t>(out.size() + 1), c});
  return out;
}

nlohmann::json serverInfoMessage(const std::string& site_name, const std::string& session_id) {
  // No capabilities: clients neither publish, call services nor set parameters here.
  return {{"op", "serverInfo"},
          {"name", "intentd"},
          {"capabilities", nlohmann::json::array()},
          {"supportedEncodings", nlohmann::json::array()},
          {"metadata", {{"site", site_name}}},
          {"sessionId", session_id}};
}

nlohmann::json advertiseMessage(const std::vector<FoxgloveChannel>& channels) {
  nlohmann::json list = nlohmann::json::array();
  for (const auto& [channel_id, c] : channels) {
    const bool binary = c.schema_encoding == "protobuf";
    list.push_back({{"id", channel_id},
                    {"topic", c.topic},
                    {"encoding", c.message_encoding},
                    {"schemaName", c.schema_name},
                    {"schema", binary ? base64(c.schema_data) : c.schema_data},
                    {"schemaEncoding", c.schema_encoding}});
  }
  return {{"op", "advertise"}, {"channels", std::move(list)}};
}

nlohmann::json statusMessage(FoxgloveStatus level, const std::string& message) {
  return {{"op", "status"}, {"level", static_cast<int>(level)}, {"message", message}};
}

FoxgloveRequest parseFoxgloveRequest(const nlohmann::json& m) {
  requireObject(m, "");
  const auto& op = member(m, "op", "");
  if (!op.is_string()) throw JsonError("/op", "expected a string");
  FoxgloveRequest r;
  if (op == "subscribe") {
    onlyMembers(m, {"op", "subscriptions"}, "");
    const auto& subs = requireArray(member(m, "subscriptions", ""), "/subscriptions", 0, kMaxSubscriptionsPerRequest);
    for (std::size_t i = 0; i < subs.size(); ++i) {
      const std::string path = childPath("/subscriptions", i);
      requireObject(subs[i], path);
      onlyMembers(subs[i], {"id", "channelId"}, path);
      r.subscriptions.emplace_back(id(member(subs[i], "id", path), childPath(path, "id")),
                                   id(member(subs[i], "channelId", path), childPath(path, "channelId")));
    }
    return r;
  }
  if (op == "unsubscribe") {
    r.op = FoxgloveRequest::Op::kUnsubscribe;
    onlyMembers(m, {"op", "subscriptionIds"}, "");
    const auto& ids =
        requireArray(member(m, "subscriptionIds", ""), "/subscriptionIds", 0, kMaxSubscriptionsPerRequest);
    for (std::size_t i = 0; i < ids.size(); ++i)
      r.subscription_ids.push_back(id(ids[i], childPath("/subscriptionIds", i)));
    return r;
  }
  throw JsonError("/op", "op '" + op.get<std::string>() + "' is not served (intentd advertises no capabilities)");
}

MessageDataHeader messageDataHeader(std::uint32_t subscription_id, std::uint64_t timestamp_ns) {
  MessageDataHeader h{};
  h[0] = 0x01;
  for (int i = 0; i < 4; ++i) h[1 + i] = static_cast<std::uint8_t>(subscription_id >> (8 * i));
  for (int i = 0; i < 8; ++i) h[5 + i] = static_cast<std::uint8_t>(timestamp_ns >> (8 * i));
  return h;
}

}  // namespace intent::server
