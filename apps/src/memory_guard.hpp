#pragma once
// The memory check of the solving subcommands: the run's peak memory is estimated before any
// computing (couple::EstimateMemory) and compared with the limit, --max-memory or else the memory
// the system has available. Above the limit the run is refused (exit 2) in a second, instead of
// being killed or swapping after minutes of work; above half of it, a warning.
#include <optional>
#include <string>

#include "couple/case.hpp"
#include "couple/coupler.hpp"

namespace aerocouple_cli {

inline constexpr const char* kMaxMemoryHelp =
    "refuse the run (exit 2) if its estimated peak memory exceeds SIZE (bytes, or with K, M, G, "
    "T: powers of 1024, e.g. 512M, 4G); default: the memory the system has available "
    "(MemAvailable); a warning above half of it";

/// nullopt: go on (a warning may have been written to stderr); otherwise the exit code.
/// `max_memory` empty: the system's available memory (no check where it cannot be read).
std::optional<int> CheckMemory(const couple::Case& c, const couple::CouplerOptions& options,
                               const std::string& max_memory, bool quiet);

}  // namespace aerocouple_cli
