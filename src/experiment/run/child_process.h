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
  // SCHED_BATCH (same nice level, no privilege needed): once woken, it waits for the running process
  // to sleep or use up its time slice instead of preempting it.
  bool batch_scheduling = false;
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
  // A descriptor that poll() reports readable once the child has exited (pidfd); -1 where the kernel
  // has none, then waitForAnyExit() falls back to short sleeps.
  int exitFd() const { return exit_fd_; }
  // Non-blocking: reaps the child if it has exited.
  bool running();
  // Exit code (128 + signal when killed); nullopt while running.
  std::optional<int> exitCode() const { return exit_code_; }
  void signalGroup(int signal_number) const;
  // SIGTERM to the whole group, SIGKILL after `grace` if the child has not exited; always reaps.
  void stop(std::chrono::milliseconds grace = std::chrono::milliseconds(2000));

 private:
  void closeExitFd();

  pid_t pid_ = -1;
  int exit_fd_ = -1;
  std::optional<int> exit_code_;
};

// Blocks until one of `children` that is still running exits, or until `timeout` has passed, or a
// signal arrives: no polling interval, so the end of a game is noticed at once.
void waitForAnyExit(std::vector<ChildProcess*> children, std::chrono::milliseconds timeout);

// Stops many children at once: SIGTERM to every group, one shared grace period, then SIGKILL.
void stopAll(std::vector<ChildProcess>& children, std::chrono::milliseconds grace);

}  // namespace pg::experiment
