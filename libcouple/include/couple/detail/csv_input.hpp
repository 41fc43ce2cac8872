#pragma once
// A strict reader of the project's CSV input files. '#' lines before the header are comments
// (kept, for files whose header carries metadata); then a header row of unique column names, each
// among the allowed ones; then rows with exactly as many cells as the header. Every error names the
// file and the line. Cells are trimmed; RFC 4180 quoting (as couple::FormatCsv writes it) is
// undone, so the project's own tables read back.
// Not part of the stable API (namespace detail), but installed: libcouple's validation suite and
// the aerocouple program share it, so that every CSV input is held to the same rules.
#include <filesystem>
#include <istream>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "couple/export.hpp"

namespace couple::detail {

struct COUPLE_EXPORT CsvInput {
  std::string file;                   ///< as given, for messages
  std::vector<std::string> comments;  ///< the '#' lines, without the '#' and leading blank
  std::vector<std::string> columns;
  std::vector<std::vector<std::string>> rows;
  std::vector<int> row_lines;  ///< 1-based line of each row

  /// Index of a column, or nothing.
  std::optional<std::size_t> Column(const std::string& name) const;
  /// The cell of row `r` in column `name` ("" when the column is absent).
  const std::string& Cell(std::size_t r, const std::string& name) const;
  /// The cell as a finite number; blank -> nothing. A bad number throws naming file:line:column.
  std::optional<double> Number(std::size_t r, const std::string& name) const;
  /// "file:line: column = 'text'" prefix of an error about a cell.
  std::string Where(std::size_t r, const std::string& name) const;
};

/// Reads `path`. `allowed` lists the accepted column names, `required` those that must be there.
/// Throws std::runtime_error with "file:line: what" on any problem.
COUPLE_EXPORT CsvInput ReadCsvInput(const std::filesystem::path& path,
                                    const std::vector<std::string>& allowed,
                                    const std::vector<std::string>& required);

/// As above, from a stream already open; `file` stands for the file name in messages.
COUPLE_EXPORT CsvInput ReadCsvInput(std::istream& stream, const std::string& file,
                                    const std::vector<std::string>& allowed,
                                    const std::vector<std::string>& required);

/// s without leading and trailing blanks, tabs and carriage returns.
COUPLE_EXPORT std::string TrimBlank(const std::string& s);

}  // namespace couple::detail
