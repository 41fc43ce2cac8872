#include "couple/detail/stations_input.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <stdexcept>

#include "couple/detail/csv_input.hpp"

namespace couple::detail {

StationsInput ReadStationsInput(std::istream& in, const std::string& path) {
  StationsInput out;
  std::string raw;
  int line_no = 0;
  bool header_seen = false;
  while (std::getline(in, raw)) {
    ++line_no;
    const auto hash = raw.find('#');
    const std::string line = TrimBlank(hash == std::string::npos ? raw : raw.substr(0, hash));
    if (line.empty()) continue;
    std::vector<std::string> fields;
    std::vector<int> columns;  // 1-based character column where each field starts
    std::size_t start = 0;
    const std::size_t offset = raw.find_first_not_of(" \t");
    while (true) {
      const auto comma = line.find(',', start);
      const std::string f =
          line.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
      const auto lead = f.find_first_not_of(" \t");
      columns.push_back(
          static_cast<int>(offset + start + (lead == std::string::npos ? 0 : lead) + 1));
      fields.push_back(TrimBlank(f));
      if (comma == std::string::npos) break;
      start = comma + 1;
    }
    const std::string where = path + ":" + std::to_string(line_no);
    if (!header_seen) {
      if (fields.size() != 2 || fields[0] != "x" || fields[1] != "r")
        throw std::runtime_error(where + ":1: expected the header 'x,r', found '" + line + "'");
      header_seen = true;
      continue;
    }
    if (fields.size() != 2)
      throw std::runtime_error(where + ":" + std::to_string(columns.back()) +
                               ": expected 2 columns (x,r), found " +
                               std::to_string(fields.size()));
    Eigen::Vector2d p;
    for (int k = 0; k < 2; ++k) {
      const std::string& f = fields[static_cast<std::size_t>(k)];
      const char* name = k == 0 ? "x" : "r";
      const std::string at = where + ":" + std::to_string(columns[static_cast<std::size_t>(k)]);
      if (f.empty()) throw std::runtime_error(at + ": column " + name + " is empty");
      char* end = nullptr;
      errno = 0;
      const double v = std::strtod(f.c_str(), &end);
      if (end != f.c_str() + f.size() || errno == ERANGE || !std::isfinite(v))
        throw std::runtime_error(at + ": column " + name + ": '" + f + "' is not a finite number");
      p[k] = v;
    }
    out.stations.push_back(p);
    out.lines.push_back(line_no);
  }
  if (!header_seen)
    throw std::runtime_error(path + ": empty file; expected the header 'x,r' and stations");
  return out;
}

StationsInput ReadStationsInput(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path.string() + ": cannot open the file");
  return ReadStationsInput(in, path.string());
}

}  // namespace couple::detail
