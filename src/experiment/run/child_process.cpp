#include "experiment/run/child_process.h"

#include <fcntl.h>
#include <poll.h>
#include <sched.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <thread>

extern char** environ;

namespace pg::experiment {
namespace {

int decodeStatus(int status) {
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
  return -1;
}

// Everything the child needs is prepared before fork: after it only async-signal-safe calls happen.
struct PreparedExec {
  std::string working_dir;
  std::vector<std::string> arg_storage;
  std::vector<std::string> env_storage;
  std::vector<char*> argv;
  std::vector<char*> envp;
  bool batch_scheduling = false;
};

PreparedExec prepare(const LaunchSpec& spec) {
  PreparedExec p;
  p.working_dir = spec.working_dir.string();
  p.arg_storage.push_back(spec.program.string());
  p.arg_storage.insert(p.arg_storage.end(), spec.args.begin(), spec.args.end());
  for (char** e = environ; e && *e; ++e) {
    const std::string entry(*e);
    bool overridden = false;
    for (const auto& [name, value] : spec.env) overridden = overridden || entry.rfind(name + "=", 0) == 0;
    if (!overridden) p.env_storage.push_back(entry);
  }
  for (const auto& [name, value] : spec.env) p.env_storage.push_back(name + "=" + value);
  for (auto& a : p.arg_storage) p.argv.push_back(a.data());
  p.argv.push_back(nullptr);
  for (auto& e : p.env_storage) p.envp.push_back(e.data());
  p.envp.push_back(nullptr);
  p.batch_scheduling = spec.batch_scheduling;
  return p;
}

[[noreturn]] void childAfterFork(const PreparedExec& p, int output_fd, int error_pipe, pid_t parent) {
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (::getppid() != parent) ::_exit(127);  // the parent died before prctl took effect
  ::setpgid(0, 0);
  // Only a matter of speed: where the kernel refuses it, the child runs with the default policy.
  if (p.batch_scheduling) {
    const sched_param no_priority{};
    ::sched_setscheduler(0, SCHED_BATCH, &no_priority);
  }
  if (!p.working_dir.empty() && ::chdir(p.working_dir.c_str()) != 0) {
    const int error = errno;
    [[maybe_unused]] const ssize_t ignored = ::write(error_pipe, &error, sizeof error);
    ::_exit(127);
  }
  const int null_fd = ::open("/dev/null", O_RDONLY);
  if (null_fd >= 0) ::dup2(null_fd, STDIN_FILENO);
  ::dup2(output_fd, STDOUT_FILENO);
  ::dup2(output_fd, STDERR_FILENO);
  // Signals the parent ignores stay ignored across exec; give the child the defaults back.
  ::signal(SIGINT, SIG_DFL);
  ::signal(SIGTERM, SIG_DFL);
  ::signal(SIGPIPE, SIG_DFL);
  ::execve(p.argv[0], p.argv.data(), p.envp.data());
  const int error = errno;
  [[maybe_unused]] const ssize_t ignored = ::write(error_pipe, &error, sizeof error);
  ::_exit(127);
}

// A pidfd for `pid` (Linux 5.3+), -1 where there is none.
int openExitFd(pid_t pid) {
#ifdef SYS_pidfd_open
  const long fd = ::syscall(SYS_pidfd_open, pid, 0);
  if (fd < 0) return -1;
  ::fcntl(static_cast<int>(fd), F_SETFD, FD_CLOEXEC);  // pidfds are close-on-exec already; be sure
  return static_cast<int>(fd);
#else
  (void)pid;
  return -1;
#endif
}

}  // namespace

ChildProcess::ChildProcess(const LaunchSpec& spec) {
  const PreparedExec prepared = prepare(spec);
  const int output_fd = ::open(spec.output.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (output_fd < 0) throw std::runtime_error(spec.output.string() + ": " + std::strerror(errno));
  int error_pipe[2];
  if (::pipe2(error_pipe, O_CLOEXEC) != 0) {
    ::close(output_fd);
    throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
  }
  const pid_t parent = ::getpid();
  pid_ = ::fork();
  if (pid_ == 0) childAfterFork(prepared, output_fd, error_pipe[1], parent);
  const int fork_error = errno;
  ::close(output_fd);
  ::close(error_pipe[1]);
  if (pid_ < 0) {
    ::close(error_pipe[0]);
    throw std::runtime_error(std::string("fork: ") + std::strerror(fork_error));
  }
  // Also set the group from here, so a signal sent right after the constructor reaches the group.
  ::setpgid(pid_, pid_);
  int exec_error = 0;
  ssize_t n = 0;
  do {
    n = ::read(error_pipe[0], &exec_error, sizeof exec_error);
  } while (n < 0 && errno == EINTR);
  ::close(error_pipe[0]);
  if (n == static_cast<ssize_t>(sizeof exec_error)) {
    int status = 0;
    ::waitpid(pid_, &status, 0);
    pid_ = -1;
    throw std::runtime_error("cannot run " + spec.program.string() + ": " + std::strerror(exec_error));
  }
  exit_fd_ = openExitFd(pid_);
}

ChildProcess::ChildProcess(ChildProcess&& other) noexcept
    : pid_(other.pid_), exit_fd_(other.exit_fd_), exit_code_(other.exit_code_) {
  other.pid_ = -1;
  other.exit_fd_ = -1;
}

ChildProcess::~ChildProcess() {
  if (pid_ > 0 && running()) stop(std::chrono::milliseconds(500));
  closeExitFd();
}

void ChildProcess::closeExitFd() {
  if (exit_fd_ >= 0) ::close(exit_fd_);
  exit_fd_ = -1;
}

bool ChildProcess::running() {
  if (pid_ <= 0 || exit_code_) return false;
  int status = 0;
  const pid_t r = ::waitpid(pid_, &status, WNOHANG);
  if (r == pid_) {
    exit_code_ = decodeStatus(status);
    return false;
  }
  return r == 0;
}

void ChildProcess::signalGroup(int signal_number) const {
  if (pid_ > 0) ::kill(-pid_, signal_number);
}

void ChildProcess::stop(std::chrono::milliseconds grace) {
  if (pid_ <= 0) return;
  if (running()) {
    signalGroup(SIGTERM);
    const auto deadline = std::chrono::steady_clock::now() + grace;
    while (running() && std::chrono::steady_clock::now() < deadline)
      waitForAnyExit({this}, std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now()));
  }
  // The group may hold grandchildren even after the leader exited.
  signalGroup(SIGKILL);
  if (!exit_code_) {
    int status = 0;
    if (::waitpid(pid_, &status, 0) == pid_) exit_code_ = decodeStatus(status);
  }
}

void stopAll(std::vector<ChildProcess>& children, std::chrono::milliseconds grace) {
  for (auto& child : children)
    if (child.running()) child.signalGroup(SIGTERM);
  const auto deadline = std::chrono::steady_clock::now() + grace;
  const auto anyRunning = [&children] {
    bool any = false;
    for (auto& child : children) any = child.running() || any;
    return any;
  };
  while (anyRunning() && std::chrono::steady_clock::now() < deadline) {
    std::vector<ChildProcess*> all;
    for (auto& child : children) all.push_back(&child);
    waitForAnyExit(all, std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now()));
  }
  for (auto& child : children) child.stop(std::chrono::milliseconds(0));
}

void waitForAnyExit(std::vector<ChildProcess*> children, std::chrono::milliseconds timeout) {
  std::vector<pollfd> fds;
  bool without_fd = false;
  for (ChildProcess* child : children) {
    if (!child->running()) continue;
    if (child->exitFd() < 0) without_fd = true;
    else fds.push_back(pollfd{child->exitFd(), POLLIN, 0});
  }
  const auto wait = std::max(std::chrono::milliseconds(0), timeout);
  if (without_fd) {
    // No pidfd (an old kernel): look again soon.
    std::this_thread::sleep_for(std::min(wait, std::chrono::milliseconds(5)));
    return;
  }
  if (fds.empty()) return;  // nobody left to wait for
  // EINTR (a signal: Ctrl-C, SIGTERM) simply returns; the caller looks at its stop flag.
  ::poll(fds.data(), fds.size(), static_cast<int>(std::min<long long>(wait.count(), 1 << 30)));
}

}  // namespace pg::experiment
