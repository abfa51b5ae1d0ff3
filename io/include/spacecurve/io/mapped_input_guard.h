#pragma once
/// \file mapped_input_guard.h
/// \brief Point files are read through memory maps; a file truncated (or a disk failing) while it is read
/// raises SIGBUS on the next page touched. Programs install this guard to turn that into one error line.

namespace spacecurve::io {

/// \brief Installs a SIGBUS handler that prints `spacecurve: <file>: changed or became unreadable while
/// being read; expected ...` for the input being read at the time and exits with code 3 (input error).
/// Outputs are written after the inputs are read, through temporary files, so nothing half-written is left.
/// A SIGBUS not caused by a mapped input gets the system's default action. For programs, not libraries:
/// it replaces any SIGBUS handler the process had.
void installMappedInputGuard();

}  // namespace spacecurve::io
