#pragma once
/// A numeric CSV table as navigation and trajectory files come: one header line naming the columns,
/// then rows of numbers; comma separated; blank lines and `#` lines skipped; columns in any order,
/// extra columns kept but unused. Every error names the file and line: a missing column, a short row,
/// a cell that is not a finite number.
#include <cstddef>
#include <filesystem>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace terrlab {

class CsvError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct CsvTable {
  std::string name;                        ///< the file, for messages
  std::map<std::string, std::size_t> column;
  std::vector<std::vector<double>> rows;
  std::vector<int> line;                   ///< file line of each row

  bool has(const std::string& c) const { return column.count(c) != 0; }
  /// rows[i][column c]; the column must exist (checked by the reader for required ones).
  double at(std::size_t i, const std::string& c) const { return rows[i][column.at(c)]; }
  /// "FILE:LINE: " of row i.
  std::string where(std::size_t i) const { return name + ":" + std::to_string(line[i]) + ": "; }
};

/// One line's comma-separated cells, each trimmed of blanks and CR (a trailing comma gives an empty cell).
std::vector<std::string> split_csv_line(const std::string& line);
/// s without leading and trailing blanks, tabs and CR.
std::string trim_blanks(const std::string& s);

/// Parses text; `required` columns must be in the header. Throws CsvError.
CsvTable parse_csv_table(const std::string& text, const std::string& name, const std::vector<std::string>& required);
/// Reads and parses a file. Throws CsvError (also when the file cannot be opened).
CsvTable read_csv_table(const std::filesystem::path& file, const std::vector<std::string>& required);

}  // namespace terrlab
