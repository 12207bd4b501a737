#pragma once
// A child program (server or player) in its own process group, with its output appended to a file.
// The child dies with us: it gets SIGKILL when the thread that started it goes away, so a killed
// experiment never leaves a game running that would later write into a resumed run's weights.
#include <sys/types.h>

#include <chrono>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace pg::experiment {

struct LaunchSpec {
  std::filesystem::path program;
  std::vector<std::string> args;                           // without argv[0]
  std::filesystem::path output;                            // stdout and stderr are appended here
  std::vector<std::pair<std::string, std::string>> env;    // set on top of our environment
  std::filesystem::path working_dir;                       // empty: ours
};

class ChildProcess {
 public:
  // Throws std::runtime_error when the program cannot be started (missing, not executable...).
  explicit ChildProcess(const LaunchSpec& spec);
  ~ChildProcess();  // kills the group if it is still running
  ChildProcess(ChildProcess&& other) noexcept;
  ChildProcess& operator=(ChildProcess&&) = delete;
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  pid_t pid() const { return pid_; }
  // Non-blocking: reaps the child if it has exited.
  bool running();
  // Exit code (128 + signal when killed); nullopt while running.
  std::optional<int> exitCode() const { return exit_code_; }
  void signalGroup(int signal_number) const;
  // SIGTERM to the whole group, SIGKILL after `grace` if the child has not exited; always reaps.
  void stop(std::chrono::milliseconds grace = std::chrono::milliseconds(2000));

 private:
  pid_t pid_ = -1;
  std::optional<int> exit_code_;
};

// Stops many children at once: SIGTERM to every group, one shared grace period, then SIGKILL.
void stopAll(std::vector<ChildProcess>& children, std::chrono::milliseconds grace);

}  // namespace pg::experiment
