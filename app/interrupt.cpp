#include "app/interrupt.h"

#include <csignal>
#include <initializer_list>

#include <pthread.h>

namespace srsplan::app {

namespace {

std::atomic<bool> g_interrupted{false};
std::atomic<int> g_signal{0};
static_assert(std::atomic<bool>::is_always_lock_free && std::atomic<int>::is_always_lock_free,
              "the signal handler may only touch lock-free atomics");

// The first SIGINT or SIGTERM: note it and give both signals back their default action, so that the next
// one ends the program. Only async-signal-safe calls (lock-free atomics, sigaction).
void OnInterrupt(int signal) {
  int none = 0;
  g_signal.compare_exchange_strong(none, signal);
  g_interrupted.store(true);
  struct sigaction action {};
  action.sa_handler = SIG_DFL;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

}  // namespace

void InstallInterruptHandlers() {
  struct sigaction action {};
  action.sa_handler = OnInterrupt;
  sigemptyset(&action.sa_mask);
  sigaddset(&action.sa_mask, SIGINT);
  sigaddset(&action.sa_mask, SIGTERM);
  action.sa_flags = SA_RESTART;  // system calls under way resume: the flag is read at the next safe point
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

const std::atomic<bool>* InterruptFlag() { return &g_interrupted; }

bool InterruptRequested() { return g_interrupted.load(); }

int InterruptExitCode() {
  const int s = g_signal.load();
  return s == 0 ? 0 : 128 + s;
}

const char* InterruptSignalName() {
  switch (g_signal.load()) {
    case SIGINT: return "SIGINT";
    case SIGTERM: return "SIGTERM";
    default: return "";
  }
}

void ThrowIfInterrupted() {
  if (InterruptRequested()) throw Interrupted{};
}

HeldInterrupts::HeldInterrupts() {
  sigset_t set;
  sigemptyset(&set);
  for (int s : {SIGINT, SIGTERM, SIGHUP, SIGQUIT}) sigaddset(&set, s);
  pthread_sigmask(SIG_BLOCK, &set, &old_);
}

HeldInterrupts::~HeldInterrupts() { pthread_sigmask(SIG_SETMASK, &old_, nullptr); }

}  // namespace srsplan::app
