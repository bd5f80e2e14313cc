#include "server_process.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>

namespace intent::test {

std::string intentdPath() { return INTENTD_PATH; }
std::string sourceDir() { return INTENT_SOURCE_DIR; }

namespace {

std::string tempPath(const char* stem) {
  std::string path = std::string("/tmp/") + stem + "-XXXXXX";
  const int fd = mkstemp(path.data());
  if (fd >= 0) close(fd);
  return path;
}

pid_t spawn(const std::vector<std::string>& args, const std::map<std::string, std::string>& env, int out_fd,
            const std::string& err_path) {
  const pid_t pid = fork();
  if (pid != 0) return pid;
  // Child: stdout to the pipe, stderr to a file, then exec.
  dup2(out_fd, STDOUT_FILENO);
  const int err = open(err_path.c_str(), O_WRONLY | O_TRUNC);
  if (err >= 0) dup2(err, STDERR_FILENO);
  for (const auto& [k, v] : env) setenv(k.c_str(), v.c_str(), 1);
  std::vector<char*> argv;
  std::string path = intentdPath();
  argv.push_back(path.data());
  std::vector<std::string> copy = args;
  for (auto& a : copy) argv.push_back(a.data());
  argv.push_back(nullptr);
  execv(path.c_str(), argv.data());
  _exit(127);
}

int waitFor(pid_t pid, std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < deadline) {
    int status = 0;
    const pid_t r = waitpid(pid, &status, WNOHANG);
    if (r == pid) return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return -1;
}

std::string readAll(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

ServerProcess::ServerProcess(std::vector<std::string> args, std::map<std::string, std::string> env,
                             std::chrono::seconds timeout) {
  stderr_path_ = tempPath("intentd-stderr");
  int fds[2];
  if (pipe(fds) != 0) throw std::runtime_error("pipe failed");
  pid_ = spawn(args, env, fds[1], stderr_path_);
  close(fds[1]);
  std::string line;
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (line.find('\n') == std::string::npos && std::chrono::steady_clock::now() < deadline) {
    pollfd p{fds[0], POLLIN, 0};
    if (poll(&p, 1, 100) <= 0) continue;
    char buf[256];
    const ssize_t n = read(fds[0], buf, sizeof buf);
    if (n <= 0) break;
    line.append(buf, static_cast<std::size_t>(n));
  }
  close(fds[0]);  // later stdout lines go nowhere; intentd prints only this one
  const std::string marker = "listening on ";
  const auto at = line.find(marker);
  if (at == std::string::npos) {
    stop(SIGKILL, std::chrono::milliseconds(2000));
    throw std::runtime_error("intentd did not start: " + line + " / " + stderrText());
  }
  url_ = line.substr(at + marker.size());
  url_ = url_.substr(0, url_.find('\n'));
  port_ = static_cast<unsigned short>(std::stoi(url_.substr(url_.rfind(':') + 1)));
}

ServerProcess::~ServerProcess() {
  if (pid_ > 0) stop(SIGKILL, std::chrono::milliseconds(2000));
  if (!stderr_path_.empty()) unlink(stderr_path_.c_str());
}

int ServerProcess::stop(int signal, std::chrono::milliseconds timeout) {
  if (pid_ <= 0) return -1;
  kill(pid_, signal);
  int status = waitFor(pid_, timeout);
  if (status < 0) {
    kill(pid_, SIGKILL);
    waitFor(pid_, std::chrono::milliseconds(2000));
  }
  pid_ = -1;
  return status;
}

int ServerProcess::wait(std::chrono::milliseconds timeout) {
  if (pid_ <= 0) return -1;
  const int status = waitFor(pid_, timeout);
  if (status >= 0) pid_ = -1;
  return status;
}

std::string ServerProcess::stderrText() const { return readAll(stderr_path_); }

int runToCompletion(const std::vector<std::string>& args, std::string& out, std::string& err,
                    std::chrono::milliseconds timeout) {
  const std::string out_path = tempPath("intentd-out"), err_path = tempPath("intentd-err");
  const int out_fd = open(out_path.c_str(), O_WRONLY | O_TRUNC);
  const pid_t pid = spawn(args, {}, out_fd, err_path);
  close(out_fd);
  int status = waitFor(pid, timeout);
  if (status < 0) {
    kill(pid, SIGKILL);
    waitFor(pid, std::chrono::milliseconds(2000));
  }
  out = readAll(out_path);
  err = readAll(err_path);
  unlink(out_path.c_str());
  unlink(err_path.c_str());
  return status;
}

}  // namespace intent::test
