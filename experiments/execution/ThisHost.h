#pragma once
#include <string>

namespace hopperlab {

// Where and when a run stands, as a run records it about itself: the
// output lock names them for whoever finds the folder busy, the
// provenance for whoever reads the results file later.

// The machine's host name, or "unknown" when the system gives none.
std::string hostName();

// The current time in UTC, ISO 8601 to the second: "2026-12-15T08:40:00Z".
std::string utcNow();

}  // namespace hopperlab
