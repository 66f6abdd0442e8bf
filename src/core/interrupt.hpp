#pragma once
// Stop requests: Ctrl-C (SIGINT) and what batch schedulers and closing terminals send (SIGTERM,
// SIGHUP). Long runs poll interrupted() and stop cleanly after the step in progress, leaving
// valid outputs.
namespace hygear {

/// Installs the handler for SIGINT, SIGTERM and SIGHUP; it records the first signal. A repeat
/// within a second is ignored (the same request delivered twice), a later one ends the process.
void install_interrupt_handler();
bool interrupted();
/// The signal that asked to stop (SIGINT, SIGTERM or SIGHUP), 0 if none.
int interrupt_signal();
/// The exit code of a run stopped by that signal, as a shell reports a process killed by it:
/// 128 + signal (130 SIGINT, 143 SIGTERM, 129 SIGHUP); 0 when not interrupted.
int interrupted_exit_code();

}  // namespace hygear
