#include "couple/detail/csv_input.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <set>
#include <stdexcept>

#include "yaml_reader.hpp"

namespace couple::detail {

std::string TrimBlank(const std::string& s) {
  const auto a = s.find_first_not_of(" \t\r");
  if (a == std::string::npos) return {};
  const auto b = s.find_last_not_of(" \t\r");
  return s.substr(a, b - a + 1);
}

namespace {

// The cells of one record: RFC 4180 quoting ("a, b" and "say ""hi""") is undone; unquoted cells
// are trimmed. `open_quote` is set when the record ends inside quotes (it continues on the next
// line).
std::vector<std::string> SplitCells(const std::string& record, bool& open_quote) {
  std::vector<std::string> out;
  std::string cell;
  bool quoted = false, was_quoted = false;
  for (std::size_t i = 0; i < record.size(); ++i) {
    const char c = record[i];
    if (quoted) {
      if (c == '"' && i + 1 < record.size() && record[i + 1] == '"') {
        cell += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        cell += c;
      }
    } else if (c == '"' && TrimBlank(cell).empty()) {
      quoted = was_quoted = true;
      cell.clear();
    } else if (c == ',') {
      out.push_back(was_quoted ? cell : TrimBlank(cell));
      cell.clear();
      was_quoted = false;
    } else {
      cell += c;
    }
  }
  open_quote = quoted;
  out.push_back(was_quoted ? cell : TrimBlank(cell));
  return out;
}

}  // namespace

std::optional<std::size_t> CsvInput::Column(const std::string& name) const {
  for (std::size_t k = 0; k < columns.size(); ++k)
    if (columns[k] == name) return k;
  return std::nullopt;
}

const std::string& CsvInput::Cell(std::size_t r, const std::string& name) const {
  static const std::string kEmpty;
  const auto k = Column(name);
  return k ? rows.at(r).at(*k) : kEmpty;
}

std::string CsvInput::Where(std::size_t r, const std::string& name) const {
  return file + ":" + std::to_string(row_lines.at(r)) + ": " + name + " = '" + Cell(r, name) + "'";
}

std::optional<double> CsvInput::Number(std::size_t r, const std::string& name) const {
  const std::string& text = Cell(r, name);
  if (text.empty()) return std::nullopt;
  double v = 0.0;
  const char* first = text.data();
  if (*first == '+') ++first;  // from_chars does not take a leading '+'
  const auto [ptr, ec] = std::from_chars(first, text.data() + text.size(), v);
  if (ec != std::errc() || ptr != text.data() + text.size() || !std::isfinite(v))
    throw std::runtime_error(Where(r, name) + ": not a finite number");
  return v;
}

CsvInput ReadCsvInput(const std::filesystem::path& path, const std::vector<std::string>& allowed,
                      const std::vector<std::string>& required) {
  std::ifstream stream(path);
  if (!stream) throw std::runtime_error(path.string() + ": cannot be opened");
  return ReadCsvInput(stream, path.string(), allowed, required);
}

CsvInput ReadCsvInput(std::istream& stream, const std::string& file,
                      const std::vector<std::string>& allowed,
                      const std::vector<std::string>& required) {
  CsvInput in;
  in.file = file;
  std::string line;
  int line_no = 0;
  bool have_header = false;
  while (std::getline(stream, line)) {
    ++line_no;
    const int first_line = line_no;
    std::string t = TrimBlank(line);
    if (t.empty()) continue;
    if (t[0] == '#') {
      if (have_header)
        throw std::runtime_error(in.file + ":" + std::to_string(line_no) +
                                 ": a '#' comment after the header row (comments go above it)");
      in.comments.push_back(TrimBlank(t.substr(1)));
      continue;
    }
    bool open_quote = false;
    auto cells = SplitCells(t, open_quote);
    while (open_quote && std::getline(stream, line)) {  // a quoted cell spans lines
      ++line_no;
      t += "\n" + line;
      cells = SplitCells(t, open_quote);
    }
    if (open_quote)
      throw std::runtime_error(in.file + ":" + std::to_string(first_line) +
                               ": a quoted cell is not closed");
    if (!have_header) {
      std::set<std::string> seen;
      for (const auto& c : cells) {
        if (c.empty())
          throw std::runtime_error(in.file + ":" + std::to_string(line_no) +
                                   ": an empty column name in the header");
        if (!seen.insert(c).second)
          throw std::runtime_error(in.file + ":" + std::to_string(line_no) + ": column '" + c +
                                   "' appears twice in the header");
        bool known = false;
        for (const auto& a : allowed) known = known || a == c;
        if (!known) {
          const std::string hint = Suggest(c, allowed);
          throw std::runtime_error(in.file + ":" + std::to_string(line_no) + ": unknown column '" +
                                   c + "'" +
                                   (hint.empty() ? "" : " (did you mean '" + hint + "'?)") +
                                   "; accepted: " + JoinList(allowed));
        }
      }
      for (const auto& need : required)
        if (!seen.count(need))
          throw std::runtime_error(in.file + ":" + std::to_string(line_no) +
                                   ": the header lacks column '" + need + "'");
      in.columns = cells;
      have_header = true;
      continue;
    }
    if (cells.size() != in.columns.size())
      throw std::runtime_error(in.file + ":" + std::to_string(line_no) + ": " +
                               std::to_string(cells.size()) + " cells, the header has " +
                               std::to_string(in.columns.size()));
    in.rows.push_back(cells);
    in.row_lines.push_back(first_line);
  }
  if (!have_header) throw std::runtime_error(in.file + ": no header row");
  return in;
}

}  // namespace couple::detail
