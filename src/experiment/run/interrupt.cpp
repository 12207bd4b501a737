#include "experiment/run/interrupt.h"

#include <signal.h>

#include <atomic>

namespace pg::experiment {
namespace {

volatile sig_atomic_t received_signal = 0;

extern "C" void recordSignal(int signal_number) { received_signal = signal_number; }

}  // namespace

void InterruptFlag::install() {
  struct sigaction action {};
  action.sa_handler = recordSignal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = 0;  // no SA_RESTART: sleeps end early and loops notice at once
  for (const int s : {SIGINT, SIGTERM, SIGHUP}) ::sigaction(s, &action, nullptr);
  ::signal(SIGPIPE, SIG_IGN);
}

bool InterruptFlag::raised() { return received_signal != 0; }
int InterruptFlag::signalNumber() { return received_signal; }

}  // namespace pg::experiment
