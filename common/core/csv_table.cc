#include "common/core/csv_table.h"

#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

#include "common/core/text_file.h"

namespace terrlab {
std::string trim_blanks(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, ',')) out.push_back(trim_blanks(cell));
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

CsvTable parse_csv_table(const std::string& text, const std::string& name, const std::vector<std::string>& required) {
  CsvTable t;
  t.name = name;
  std::istringstream in(text);
  std::string raw;
  int line_no = 0;
  bool have_header = false;
  std::vector<std::string> names;
  auto fail = [&](const std::string& what) { throw CsvError(name + ":" + std::to_string(line_no) + ": " + what); };
  while (std::getline(in, raw)) {
    ++line_no;
    const std::string s = trim_blanks(raw);
    if (s.empty() || s[0] == '#') continue;
    const auto cells = split_csv_line(s);
    if (!have_header) {
      for (std::size_t i = 0; i < cells.size(); ++i) {
        if (cells[i].empty()) fail("empty column name in the header");
        if (!t.column.emplace(cells[i], i).second) fail("column '" + cells[i] + "' appears twice in the header");
      }
      for (const auto& c : required) {
        if (!t.column.count(c)) fail("missing column '" + c + "' in the header");
      }
      names = cells;
      have_header = true;
      continue;
    }
    if (cells.size() != names.size()) {
      fail("row has " + std::to_string(cells.size()) + " fields, the header " + std::to_string(names.size()));
    }
    std::vector<double> row(cells.size());
    for (std::size_t i = 0; i < cells.size(); ++i) {
      const std::string& c = cells[i];
      double v = 0;
      const auto r = std::from_chars(c.data(), c.data() + c.size(), v);
      if (c.empty() || r.ec != std::errc() || r.ptr != c.data() + c.size()) {
        fail("column '" + names[i] + "': '" + c + "' is not a number");
      }
      if (!std::isfinite(v)) fail("column '" + names[i] + "' is not finite (" + c + ")");
      row[i] = v;
    }
    t.rows.push_back(std::move(row));
    t.line.push_back(line_no);
  }
  if (!have_header) throw CsvError(name + ":" + std::to_string(std::max(line_no, 1)) + ": no header line");
  return t;
}

CsvTable read_csv_table(const std::filesystem::path& file, const std::vector<std::string>& required) {
  const std::optional<std::string> text = read_text_file(file);
  if (!text) throw CsvError(file.string() + ": cannot open the file");
  return parse_csv_table(*text, file.string(), required);
}

}  // namespace terrlab
