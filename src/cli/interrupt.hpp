#pragma once
/// Ctrl-C and SIGTERM for the long-running subcommands (run, batch): instead of dying with
/// half-written output, they finish what they can finish, remove what they cannot, say how
/// to resume, and exit 130.

namespace navbed::cli {

/// Exit code of a command stopped by SIGINT or SIGTERM (128 + SIGINT, the shell's convention).
inline constexpr int kExitInterrupted = 130;

/// From now on SIGINT and SIGTERM set a flag instead of killing the process.
void CatchInterrupts();
/// Whether SIGINT or SIGTERM arrived since CatchInterrupts().
bool Interrupted();

}  // namespace navbed::cli
