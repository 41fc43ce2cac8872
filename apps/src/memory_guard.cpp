#include "memory_guard.hpp"

#include <iostream>

#include "commands.hpp"
#include "couple/memory_estimate.hpp"
#include "terminal.hpp"

namespace aerocouple_cli {

std::optional<int> CheckMemory(const couple::Case& c, const couple::CouplerOptions& options,
                               const std::string& max_memory, bool quiet) {
  std::optional<double> limit;
  std::string what;
  if (!max_memory.empty()) {
    limit = couple::ParseByteSize(max_memory, "--max-memory");
    what = "--max-memory " + couple::FormatBytes(*limit);
  } else {
    limit = couple::AvailableMemoryBytes();
    what = "the " + (limit ? couple::FormatBytes(*limit) : std::string()) +
           " the system has available";
  }
  if (!limit) return std::nullopt;
  const couple::MemoryEstimate e = couple::EstimateMemory(c, options);
  const std::string need = "the run needs about " + couple::FormatBytes(e.bytes) +
                           " of memory (estimate: " + e.basis + ")";
  if (e.bytes > *limit) {
    std::cerr << "error: " << TerminalSafe(need) << ", more than " << what
              << ": coarsen the mesh (mesh.body_rings, mesh.panels_per_ring, mesh.fin_strips, "
                 "mesh.fin_chordwise; memory grows as the square of the panel count) or, if the "
                 "memory is there, raise the limit with --max-memory\n";
    return kExitBadInput;
  }
  if (e.bytes > 0.5 * *limit && !quiet)
    std::cerr << "warning: " << TerminalSafe(need) << ", more than half of " << what << "\n";
  return std::nullopt;
}

}  // namespace aerocouple_cli
