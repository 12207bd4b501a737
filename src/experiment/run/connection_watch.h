#pragma once
// Tells when the players of a team have connected, from their shared output file: every player prints
// "player: connected as SIDE UNUM" once the server has answered its init, i.e. has given it its number.
// The game runner starts the next player only then, so the numbers follow the start order (the goalie
// first) without fixed pauses that a loaded machine might not honour. Woken by inotify when the file
// grows, so nothing waits on a timer.
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <string>

namespace pg::experiment {

class ChildProcess;

class ConnectionWatch {
 public:
  // Creates `output` if it does not exist yet (the players append to it).
  explicit ConnectionWatch(std::filesystem::path output);
  ~ConnectionWatch();
  ConnectionWatch(const ConnectionWatch&) = delete;
  ConnectionWatch& operator=(const ConnectionWatch&) = delete;

  // The "connected as" lines in the file so far.
  int connected();
  // Waits until connected() >= count, `player` has exited, `timeout` has passed or a signal arrived
  // (whichever is first); returns connected() >= count.
  bool waitFor(int count, ChildProcess& player, std::chrono::milliseconds timeout);

 private:
  void readNew();

  std::filesystem::path output_;
  int inotify_fd_ = -1;
  std::uintmax_t offset_ = 0;
  std::string carry_;  // the end of the last read that may be the start of a marker
  int connected_ = 0;
};

}  // namespace pg::experiment
