#pragma once
// SIGINT and SIGTERM ask a command to stop. The first one only sets a flag, which the solver's
// progress callback and the renderer poll: the run stops at its next sample, keeps what it
// computed (channels, recording.json, summary.json with completed: false) and leaves no
// temporary file. A second signal ends the process at once (the default action), and the next
// run into the same folder sweeps what it left. SIGXFSZ is ignored, so a write past the file-size
// limit fails with an error (and its temporary is removed) instead of killing the process.
#include <string>

namespace app {

void install_interrupt_handlers();

// True once SIGINT or SIGTERM has arrived.
bool interrupt_requested();

// "SIGINT" or "SIGTERM" (empty when none arrived).
std::string interrupt_signal_name();

// The conventional exit code of a command stopped by that signal: 128 + its number.
int interrupt_exit_code();

}  // namespace app
