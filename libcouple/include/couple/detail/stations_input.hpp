#pragma once
// The reader of `aerocouple fit`'s STATIONS.csv: the header `x,r`, then one station per line with
// exactly two finite numbers. '#' starts a comment (a whole line or the rest of one) and blank
// lines are skipped, so that measured stations can carry notes. Every error names the file, line
// and column. In the library (namespace detail, not the stable API) so that it is fuzzed with the
// other input readers.
#include <Eigen/Core>
#include <filesystem>
#include <istream>
#include <string>
#include <vector>

#include "couple/export.hpp"

namespace couple::detail {

struct COUPLE_EXPORT StationsInput {
  std::vector<Eigen::Vector2d> stations;  ///< (x, r) in the file's units
  std::vector<int> lines;                 ///< 1-based source line of each station
};

/// Throws std::runtime_error "file:line:column: what" on any problem.
COUPLE_EXPORT StationsInput ReadStationsInput(std::istream& in, const std::string& file);
/// As above from `path` ("cannot open the file" when it cannot be read).
COUPLE_EXPORT StationsInput ReadStationsInput(const std::filesystem::path& path);

}  // namespace couple::detail
