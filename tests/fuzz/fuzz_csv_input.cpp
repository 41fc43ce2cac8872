// libFuzzer target: couple::detail::ReadCsvInput (the strict reader every CSV input goes through)
// on arbitrary bytes, with the columns of `aerocouple bl`'s edge file, then every cell read back as
// a number as that command does. A bad file must be refused with std::runtime_error naming
// file:line; a crash, a sanitizer report, any other exception (std::out_of_range from a row shorter
// than the header), a broken invariant of the result or a non-finite number is a bug.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>

#include "couple/detail/csv_input.hpp"

namespace {

void Fail(const char* what) {
  std::fprintf(stderr, "ReadCsvInput: %s\n", what);
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream stream(std::string(reinterpret_cast<const char*>(data), size));
  couple::detail::CsvInput in;
  try {
    in = couple::detail::ReadCsvInput(stream, "EDGE.csv", {"s", "r", "ue", "pe", "Te"},
                                      {"s", "ue", "pe", "Te"});
  } catch (const std::runtime_error&) {
    return 0;
  }
  if (in.rows.size() != in.row_lines.size()) Fail("rows and row_lines differ in length");
  for (const auto& row : in.rows)
    if (row.size() != in.columns.size()) Fail("a row is not as wide as the header");
  for (std::size_t r = 0; r < in.rows.size(); ++r) {
    for (const std::string& name : in.columns) {
      try {
        const std::optional<double> v = in.Number(r, name);
        if (v && !std::isfinite(*v)) Fail("Number() gave a non-finite value");
      } catch (const std::runtime_error&) {
      }
    }
  }
  return 0;
}
