// Nothing a client sends may crash intentd or corrupt its state: raw bytes, deep nesting,
// oversized chunked bodies, huge headers, pipelining, WebSocket abuse.

#include <utility>  // before Asio (Boost 1.74 + g++ 12, C++20)

#include <boost/asio/connect.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/read.hpp>
#include <boost/asio/write.hpp>

#include <gtest/gtest.h>

#include "test_support.h"

namespace intent::test {
namespace {

using nlohmann::json;
using tcp = boost::asio::ip::tcp;

// Writes raw bytes, returns whatever the server answers before closing (or 2 s pass).
std::string raw(const ServerProcess& s, const std::string& bytes) {
  boost::asio::io_context io;
  tcp::socket socket(io);
  socket.connect(tcp::endpoint(boost::asio::ip::make_address("127.0.0.1"), s.port()));
  boost::system::error_code ec;
  boost::asio::write(socket, boost::asio::buffer(bytes), ec);
  socket.shutdown(tcp::socket::shutdown_send, ec);
  std::string answer;
  char buf[4096];
  timeval tv{2, 0};
  setsockopt(socket.native_handle(), SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
  for (;;) {
    const ssize_t n = ::recv(socket.native_handle(), buf, sizeof buf, 0);
    if (n <= 0) break;
    answer.append(buf, static_cast<std::size_t>(n));
  }
  return answer;
}

class Hostile : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { server_ = new ServerProcess({"--port", "0"}, {{"INTENT_TOKEN", kToken}}); }
  static void TearDownTestSuite() {
    delete server_;
    server_ = nullptr;
  }
  void TearDown() override { EXPECT_EQ(json::parse(get(*server_, "/v1/health").body)["status"], "ok"); }
  static ServerProcess* server_;
};
ServerProcess* Hostile::server_ = nullptr;

TEST_F(Hostile, GarbageBytesGet400) {
  EXPECT_NE(raw(*server_, std::string("\x00\xff\x13garbage\r\n\r\n", 14)).find("400"), std::string::npos);
  EXPECT_NE(raw(*server_, "GET / HTTP/9.9\r\n\r\n").find("HTTP/1.1 "), std::string::npos);
  raw(*server_, "GET /v1/agents HTTP/1.1\r\nHost: x\r\nContent-Length: -5\r\n\r\n");
  raw(*server_, "GET /v1/agents HTTP/1.1\r\nHo");  // truncated, then closed
}

TEST_F(Hostile, InvalidUtf8InThePathIsA404) {
  const std::string r = raw(*server_, "GET /v1/agents/\xc3\x28\xff HTTP/1.1\r\nHost: x\r\nConnection: close\r\n\r\n");
  EXPECT_NE(r.find("HTTP/1.1 404"), std::string::npos) << r;
}

TEST_F(Hostile, HugeHeadersGet431) {
  const std::string r =
      raw(*server_, "GET /v1/health HTTP/1.1\r\nHost: x\r\nX-Big: " + std::string(20000, 'a') + "\r\n\r\n");
  EXPECT_NE(r.find(" 431 "), std::string::npos) << r.substr(0, 200);
}

TEST_F(Hostile, OversizedChunkedBodyGets413) {
  std::string req = "POST /v1/detections HTTP/1.1\r\nHost: x\r\nAuthorization: Bearer " + std::string(kToken) +
                    "\r\nTransfer-Encoding: chunked\r\n\r\n";
  for (int i = 0; i < 20; ++i) req += "1000\r\n" + std::string(4096, ' ') + "\r\n";
  req += "0\r\n\r\n";
  EXPECT_NE(raw(*server_, req).find(" 413 "), std::string::npos);
}

TEST_F(Hostile, DeeplyNestedJsonIsRefusedNotFatal) {
  const std::string deep = std::string(30000, '[') + std::string(30000, ']');
  const auto r = send(*server_, "PUT", "/v1/goals", deep, kToken);
  EXPECT_EQ(r.status, 400);
  const auto unbalanced = send(*server_, "POST", "/v1/detections", std::string(60000, '{'), kToken);
  EXPECT_EQ(unbalanced.status, 400);
}

TEST_F(Hostile, WrongTypesEverywhere) {
  for (const char* body :
       {R"({"camera":3,"stamp":1,"points":[]})", R"({"camera":"cam-west","stamp":"1","points":[]})",
        R"({"camera":"cam-west","stamp":1,"points":{}})", R"({"camera":"cam-west","stamp":1,"points":[[1]]})",
        R"({"camera":"cam-west","stamp":-1,"points":[]})", R"({"camera":"cam-west","stamp":1e400,"points":[]})",
        "\"\xff\xfe\"", "null", "true", "1"}) {
    const auto r = send(*server_, "POST", "/v1/detections", body, kToken);
    EXPECT_EQ(r.status, 400) << body << " -> " << r.body;
  }
  for (const char* body :
       {R"({"goals":[]})", R"({"goals":[{"id":-1,"position":[1,1]}]})", R"({"goals":[{"id":1.5,"position":[1,1]}]})",
        R"({"goals":[{"id":99999999999999999999,"position":[1,1]}]})",
        R"({"goals":[{"id":1,"position":[1,1],"radius":0}]})", R"({"goals":"all"})"}) {
    const auto r = send(*server_, "PUT", "/v1/goals", body, kToken);
    EXPECT_EQ(r.status, 400) << body << " -> " << r.body;
  }
  // The goal set is untouched by all of that.
  EXPECT_EQ(json::parse(get(*server_, "/v1/goals").body)["goals"].size(), 3u);
}

TEST_F(Hostile, PipelinedRequestsAreAllAnswered) {
  std::string req;
  for (int i = 0; i < 20; ++i) req += "GET /v1/health HTTP/1.1\r\nHost: x\r\n\r\n";
  req += "GET /v1/health HTTP/1.1\r\nHost: x\r\nConnection: close\r\n\r\n";
  const std::string r = raw(*server_, req);
  std::size_t answers = 0;
  for (auto at = r.find("HTTP/1.1 200"); at != std::string::npos; at = r.find("HTTP/1.1 200", at + 1)) ++answers;
  EXPECT_EQ(answers, 21u);
}

TEST_F(Hostile, OversizedOrBinaryWebSocketMessagesCloseOnlyThatClient) {
  client::WsClient bad(endpointOf(*server_));
  client::WsClient good(endpointOf(*server_));
  bad.write(std::string(10000, 'x'));  // over the 4 KiB subscription limit
  bool closed = false;
  for (int i = 0; i < 30 && !closed; ++i) closed = !bad.read(std::chrono::milliseconds(1000));
  EXPECT_TRUE(closed);
  for (int i = 0; i < 3; ++i) EXPECT_TRUE(good.read(std::chrono::milliseconds(2000)));
}

}  // namespace
}  // namespace intent::test
