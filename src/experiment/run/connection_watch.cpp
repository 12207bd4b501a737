#include "experiment/run/connection_watch.h"

#include <fcntl.h>
#include <poll.h>
#include <sys/inotify.h>
#include <unistd.h>

#include <algorithm>
#include <string_view>
#include <vector>

#include "experiment/run/child_process.h"

namespace pg::experiment {
namespace {

constexpr std::string_view kMarker = "player: connected as ";

}  // namespace

ConnectionWatch::ConnectionWatch(std::filesystem::path output) : output_(std::move(output)) {
  const int fd = ::open(output_.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd >= 0) ::close(fd);
  inotify_fd_ = ::inotify_init1(IN_NONBLOCK | IN_CLOEXEC);
  if (inotify_fd_ >= 0 && ::inotify_add_watch(inotify_fd_, output_.c_str(), IN_MODIFY) < 0) {
    ::close(inotify_fd_);
    inotify_fd_ = -1;
  }
}

ConnectionWatch::~ConnectionWatch() {
  if (inotify_fd_ >= 0) ::close(inotify_fd_);
}

int ConnectionWatch::connected() {
  readNew();
  return connected_;
}

void ConnectionWatch::readNew() {
  const int fd = ::open(output_.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return;
  std::string text = carry_;
  char buffer[8192];
  for (;;) {
    const ssize_t n = ::pread(fd, buffer, sizeof buffer, static_cast<off_t>(offset_));
    if (n <= 0) break;
    text.append(buffer, static_cast<std::size_t>(n));
    offset_ += static_cast<std::uintmax_t>(n);
  }
  ::close(fd);
  std::size_t at = 0, searched_to = 0;
  while ((at = text.find(kMarker, at)) != std::string::npos) {
    ++connected_;
    at += kMarker.size();
    searched_to = at;
  }
  // Keep what could be the first part of a marker that the next read completes.
  const std::size_t keep_from = std::max(searched_to, text.size() > kMarker.size() ? text.size() - kMarker.size() : 0);
  carry_ = text.substr(keep_from);
}

bool ConnectionWatch::waitFor(int count, ChildProcess& player, std::chrono::milliseconds timeout) {
  const auto until = std::chrono::steady_clock::now() + timeout;
  while (connected() < count) {
    const auto now = std::chrono::steady_clock::now();
    if (!player.running() || now >= until) return connected() >= count;
    std::vector<pollfd> fds;
    if (inotify_fd_ >= 0) fds.push_back(pollfd{inotify_fd_, POLLIN, 0});
    if (player.exitFd() >= 0) fds.push_back(pollfd{player.exitFd(), POLLIN, 0});
    // Without inotify the file is looked at every millisecond; the limit keeps a lost event harmless.
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(until - now).count();
    const int wait_ms = static_cast<int>(std::min<long long>(left + 1, inotify_fd_ >= 0 ? 100 : 1));
    if (::poll(fds.data(), fds.size(), wait_ms) < 0) return connected() >= count;  // a signal: the caller decides
    char events[4096];
    while (inotify_fd_ >= 0 && ::read(inotify_fd_, events, sizeof events) > 0) {
    }
  }
  return true;
}

}  // namespace pg::experiment
