#pragma once
/// @file SIGINT (Ctrl-C) and SIGTERM during a run. The handler only records the signal (a
/// lock-free atomic, async-signal-safe); the caller's progress callback or run observer polls
/// InterruptSignal() (a relaxed load, no allocation) and returns false, which stops the run at
/// the next step or output (analyses/analyses.h: StepProgressFn, RunObserver::OnFrame). The analyses
/// read it only to word the "failure" of an interrupted run's summary.json. A second signal
/// more than 0.5 s after the first ends the program at once (its default action); one sooner is
/// the same stop request delivered twice (to the program and to its process group, as `timeout`
/// sends it) and is ignored.

namespace ferro {

/// Installs the handler for SIGINT and SIGTERM (the command-line program, before a run).
void InstallInterruptHandlers();
/// The signal received (SIGINT, SIGTERM), or 0.
int InterruptSignal();
/// "SIGINT", "SIGTERM" or "a signal".
const char* InterruptSignalName(int signal);
/// The exit code of a run stopped by `signal`: 128 + signal (130 for SIGINT, 143 for SIGTERM).
inline int InterruptExitCode(int signal) { return 128 + signal; }

}  // namespace ferro
