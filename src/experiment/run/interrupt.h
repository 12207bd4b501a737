#pragma once
// Ctrl-C / SIGTERM handling: the handler only records the signal; the game loops poll it and then
// stop every child cleanly. A signal handler can reach nothing but static storage, which is why this
// one flag is process-wide.
namespace pg::experiment {

class InterruptFlag {
 public:
  static void install();      // SIGINT, SIGTERM and SIGHUP raise the flag
  static bool raised();
  static int signalNumber();  // 0 while not raised
};

}  // namespace pg::experiment
