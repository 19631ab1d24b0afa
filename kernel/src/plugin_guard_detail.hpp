#pragma once
// Kernel-internal link between the plugin guards and the output writer (output_file.cpp): when
// the guards own SIGINT/SIGTERM/SIGHUP, the writer's cleanup runs from the guards' handler
// instead of a handler of its own (one handler per signal, no chaining guesswork).
namespace runsafe::detail {

/// Registers `cleanup` (async-signal-safe: it only unlinks files) to run first in the guards'
/// interrupt handler. Returns false when the guards did not take those signals (not installed,
/// or an embedder's handler was there): the caller then installs its own handler.
bool chain_interrupt_cleanup(void (*cleanup)(int)) noexcept;

}  // namespace runsafe::detail
