#pragma once

#include <atomic>

#include <signal.h>

namespace srsplan::app {

/**
 * @file
 * SIGINT and SIGTERM for the srsplan program. The first signal only sets a flag (async-signal-safe: a
 * lock-free atomic); the commands and, through their cancel hooks, the libraries check it at safe points
 * and stop there, and the staged results are removed on the way out. The handler resets itself, so a
 * second signal ends the program at once (the default action). The libraries never install handlers:
 * they only read the flag they are handed.
 */

/** Installs the handlers for SIGINT and SIGTERM (once, at the start of main). */
void InstallInterruptHandlers();

/** The flag the handlers set, for the libraries' cancel hooks (RunSpec::cancel, ...). */
const std::atomic<bool>* InterruptFlag();

/** True once SIGINT or SIGTERM has arrived. */
bool InterruptRequested();

/** The exit code for the signal that arrived: 130 for SIGINT, 143 for SIGTERM (128 + its number); 0 when none did. */
int InterruptExitCode();

/** "SIGINT" or "SIGTERM" (the signal that arrived), "" when none did. */
const char* InterruptSignalName();

/** Thrown by a command at a safe point once an interrupt arrived; main() maps it to InterruptExitCode().
 *  Not a std::exception, so that no handler of ordinary errors takes it for one. */
struct Interrupted {};

/** Throws Interrupted when an interrupt arrived. */
void ThrowIfInterrupted();

/** Holds back SIGINT, SIGTERM, SIGHUP and SIGQUIT for its lifetime (a pending one is delivered when it
 *  ends): wraps the commit of a results folder (StagedDirectory::Commit), so that a second signal, which
 *  ends the program at once, cannot arrive between its renames. */
class HeldInterrupts {
 public:
  HeldInterrupts();
  ~HeldInterrupts();
  HeldInterrupts(const HeldInterrupts&) = delete;
  HeldInterrupts& operator=(const HeldInterrupts&) = delete;

 private:
  sigset_t old_;
};

}  // namespace srsplan::app
