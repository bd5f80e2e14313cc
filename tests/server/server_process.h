#pragma once
// The real intentd as a child process for integration tests: started with arguments and
// environment, its URL read from the one line it prints on stdout, stopped by a signal.

#include <sys/types.h>

#include <chrono>
#include <map>
#include <string>
#include <vector>

namespace intent::test {

class ServerProcess {
 public:
  // Throws std::runtime_error when intentd does not print its URL within the timeout.
  explicit ServerProcess(std::vector<std::string> args, std::map<std::string, std::string> env = {},
                         std::chrono::seconds timeout = std::chrono::seconds(10));
  ~ServerProcess();
  ServerProcess(const ServerProcess&) = delete;
  ServerProcess& operator=(const ServerProcess&) = delete;

  unsigned short port() const { return port_; }
  const std::string& url() const { return url_; }
  // Sends the signal and waits; returns the exit status (-1 if it did not exit in time, then
  // the process is killed).
  int stop(int signal, std::chrono::milliseconds timeout = std::chrono::milliseconds(5000));
  // Waits for the process to exit by itself.
  int wait(std::chrono::milliseconds timeout);
  std::string stderrText() const;

 private:
  pid_t pid_ = -1;
  std::string url_;
  unsigned short port_ = 0;
  std::string stderr_path_;
};

// Runs intentd to completion (for refusals); returns exit status and fills out/err.
int runToCompletion(const std::vector<std::string>& args, std::string& out, std::string& err,
                    std::chrono::milliseconds timeout = std::chrono::milliseconds(10000));

std::string intentdPath();
std::string sourceDir();

}  // namespace intent::test
