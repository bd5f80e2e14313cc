#include "http/stream_options.h"

#include <string>
#include <vector>

#include "common/finite_number.h"
#include "intent/json/json_check.h"

namespace intent::server {

using namespace json_check;  // checks of untrusted JSON, naming the JSON Pointer

namespace {

int hexDigit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

// %XX and '+' decoded; a broken escape is refused.
std::string decoded(std::string_view s, const std::string& name) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '+') {
      out += ' ';
    } else if (s[i] == '%') {
      if (i + 2 >= s.size() || hexDigit(s[i + 1]) < 0 || hexDigit(s[i + 2]) < 0)
        throw JsonError("?" + name, "broken percent escape");
      out += static_cast<char>(hexDigit(s[i + 1]) * 16 + hexDigit(s[i + 2]));
      i += 2;
    } else {
      out += s[i];
    }
  }
  return out;
}

std::vector<std::string> commaList(const std::string& s) {
  std::vector<std::string> items;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = s.find(',', start);
    items.push_back(s.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    if (comma == std::string::npos) return items;
    start = comma + 1;
  }
}

double number(const std::string& s, const std::string& name) {
  const auto v = intent::toFiniteNumber(std::string_view(s));
  if (!v) throw JsonError("?" + name, "'" + s + "' is not a finite number");
  return *v;
}

}  // namespace

const char* encodingName(StreamEncoding e) {
  switch (e) {
    case StreamEncoding::kCbor:
      return "cbor";
    case StreamEncoding::kCompact:
      return "compact";
    case StreamEncoding::kJson:
      break;
  }
  return "json";
}

StreamOptions parseStreamQuery(std::string_view target) {
  StreamOptions options;
  const std::size_t q = target.find('?');
  if (q == std::string_view::npos) return options;
  constexpr std::size_t kMaxQuery = 4096;  // as much as a subscription message may say
  if (target.size() - q > kMaxQuery) throw JsonError("?", "query longer than 4096 bytes");
  nlohmann::json subscription = nlohmann::json::object();
  std::string_view rest = target.substr(q + 1);
  while (!rest.empty()) {
    const std::size_t amp = rest.find('&');
    const std::string_view pair = rest.substr(0, amp);
    rest = amp == std::string_view::npos ? std::string_view{} : rest.substr(amp + 1);
    if (pair.empty()) continue;
    const std::size_t eq = pair.find('=');
    const std::string name = decoded(pair.substr(0, eq), "");
    const std::string value = eq == std::string_view::npos ? "" : decoded(pair.substr(eq + 1), name);
    if (subscription.contains(name) || (name == "encoding" && options.encoding != StreamEncoding::kJson))
      throw JsonError("?" + name, "given twice");
    if (name == "encoding") {
      if (value == "cbor") options.encoding = StreamEncoding::kCbor;
      else if (value == "compact") options.encoding = StreamEncoding::kCompact;
      else if (value != "json") throw JsonError("?encoding", "must be json, cbor or compact, got '" + value + "'");
    } else if (name == "agents" || name == "fields") {
      subscription[name] = value.empty() ? nlohmann::json::array() : nlohmann::json(commaList(value));
    } else if (name == "rate_hz") {
      subscription[name] = number(value, name);
    } else if (name == "region") {
      const auto v = commaList(value);
      if (v.size() != 4) throw JsonError("?region", "must be x0,y0,x1,y1 (m)");
      subscription[name] = {{"min", {number(v[0], name), number(v[1], name)}},
                            {"max", {number(v[2], name), number(v[3], name)}}};
    } else {
      throw JsonError("?" + name, "unknown parameter (encoding, agents, fields, rate_hz, region)");
    }
  }
  options.subscription = parseSubscription(subscription);
  return options;
}

}  // namespace intent::server
