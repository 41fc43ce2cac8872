// libFuzzer target: couple::detail::ReadStationsInput (aerocouple fit's STATIONS.csv). A bad file
// must end in std::runtime_error naming where; anything else (a crash, a sanitizer report,
// another exception) and a station that is not finite, or a line number out of order, abort.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <stdexcept>
#include <string>

#include "couple/detail/stations_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  try {
    const couple::detail::StationsInput s = couple::detail::ReadStationsInput(in, "STATIONS.csv");
    if (s.stations.size() != s.lines.size()) std::abort();
    int previous = 0;
    for (std::size_t i = 0; i < s.stations.size(); ++i) {
      if (!std::isfinite(s.stations[i].x()) || !std::isfinite(s.stations[i].y())) {
        std::fprintf(stderr, "ReadStationsInput: station %zu is not finite\n", i);
        std::abort();
      }
      if (s.lines[i] <= previous) std::abort();
      previous = s.lines[i];
    }
  } catch (const std::runtime_error&) {
    // A refused file: the expected outcome for most inputs.
  }
  return 0;
}
