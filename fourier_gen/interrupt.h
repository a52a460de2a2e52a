#pragma once
// SIGINT / SIGTERM as a request to stop: the handler only sets a flag; long loops
// (packing generation, ODEC of a packing, writing a packing folder) call
// throw_if_interrupted(), so the exception unwinds through the writers, which remove
// their temporary files and folders. fourier_gen's main() then dies by the same signal.
#include <stdexcept>
#include <string>

namespace fdem {

struct Interrupted : std::runtime_error {
  int signal;
  explicit Interrupted(int sig);
};

// Installs the flag-setting handler for SIGINT and SIGTERM. A second signal while the
// first is being handled kills the process at once (the default action); what it leaves
// behind is removed by the next `pack` of the same folder (remove_stale_packing_temporaries).
void install_interrupt_handlers();

// The signal received since install_interrupt_handlers(), 0 if none.
int interrupt_signal();

// As if `sig` had been received (tests; 0 clears the request).
void request_interrupt(int sig);

// Throws Interrupted if a signal was received.
void throw_if_interrupted();

// "SIGTERM", "SIGINT" or "signal N".
std::string signal_name(int sig);

}  // namespace fdem
