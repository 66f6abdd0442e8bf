// Torque time series read from a CSV file (columns time_s, torque_Nm), linear interpolation.
#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <utility>

#include "core/errors.hpp"
#include "excitation/loads_in_time.hpp"

namespace hygear::excitation {

namespace {

const char* const kTimeColumn = "time_s";
const char* const kTorqueColumn = "torque_Nm";

std::string trim(const std::string& s) {
  const auto blank = [](unsigned char c) { return std::isspace(c) != 0; };
  auto b = std::find_if_not(s.begin(), s.end(), blank);
  auto e = std::find_if_not(s.rbegin(), s.rend(), blank).base();
  std::string t = b < e ? std::string(b, e) : std::string();
  if (t.size() >= 2 && t.front() == '"' && t.back() == '"') t = t.substr(1, t.size() - 2);
  return t;
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

/// One comma-separated cell: its trimmed text and the 1-based character column where it starts.
struct Cell {
  std::string text;
  int column = 1;
};

std::vector<Cell> split_cells(const std::string& line) {
  std::vector<Cell> cells;
  std::size_t begin = 0;
  while (true) {
    const std::size_t comma = line.find(',', begin);
    const std::string raw = line.substr(begin, comma == std::string::npos ? comma : comma - begin);
    const std::size_t first = raw.find_first_not_of(" \t");
    const int offset = static_cast<int>(first == std::string::npos ? 0 : first);
    cells.push_back({trim(raw), static_cast<int>(begin) + offset + 1});
    if (comma == std::string::npos) break;
    begin = comma + 1;
  }
  return cells;
}

/// Length of the UTF-8 sequence starting at s[i] (RFC 3629), or 0 if it is not valid UTF-8.
std::size_t utf8_length(const std::string& s, std::size_t i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned char c = byte(i);
  const std::size_t n = c < 0x80           ? 1
                        : (c >> 5) == 0x6  ? 2
                        : (c >> 4) == 0xE  ? 3
                        : (c >> 3) == 0x1E ? 4
                                           : 0;
  if (n == 0 || i + n > s.size()) return 0;
  for (std::size_t k = 1; k < n; ++k)
    if ((byte(i + k) >> 6) != 0x2) return 0;
  return n;
}

/// A text CSV holds no NUL or other control bytes (tabs aside) and is valid UTF-8.
void check_text(const std::string& path, int line_no, const std::string& line) {
  for (std::size_t i = 0; i < line.size();) {
    const unsigned char c = static_cast<unsigned char>(line[i]);
    const int column = static_cast<int>(i) + 1;
    std::ostringstream why;
    if (c == 0)
      why << "NUL byte: this is not a text CSV file";
    else if (c < 0x20 && c != '\t')
      why << "control character 0x" << std::hex << std::setw(2) << std::setfill('0')
          << static_cast<int>(c) << ": this is not a text CSV file";
    else if (utf8_length(line, i) == 0)
      why << "byte 0x" << std::hex << static_cast<int>(c)
          << " is not UTF-8 text: this is not a text CSV file";
    if (!why.str().empty()) throw InputError(path, line_no, column, "", why.str());
    i += utf8_length(line, i);
  }
}

/// Explains a cell that is not a number; hints at the usual spreadsheet export mistakes.
std::string not_a_number(const std::string& cell) {
  const std::string quoted = "'" + cell + "'";
  if (cell.find(';') != std::string::npos)
    return quoted + " is not a number: cells must be separated by ',' (not ';')";
  const std::string l = lower(cell);
  if (l.find("nan") != std::string::npos || l.find("inf") != std::string::npos)
    return quoted + " is not a finite number";
  return quoted +
         " is not a finite number (write numbers like 1.5e3, with '.' as the decimal "
         "point)";
}

// Strict, locale-independent number: the whole cell must be a finite decimal number.
// Returns "" or why the cell is not one.
std::string parse_number(const std::string& cell, double& out) {
  const char* b = cell.data();
  const char* e = b + cell.size();
  if (b != e && *b == '+') ++b;
  if (b == e) return "'' is not a finite number (the cell is empty)";
  const auto [end, ec] = std::from_chars(b, e, out);
  if (ec == std::errc::result_out_of_range && end == e)
    return "'" + cell + "' is not a finite number (out of the range of a double, about 1.8e308)";
  if (ec != std::errc() || end != e || !std::isfinite(out)) return not_a_number(cell);
  return "";
}

/// The columns time_s and torque_Nm of the header (names matched case-insensitively); every
/// name may appear once.
struct Header {
  int line = 0;
  std::size_t cells = 0;
  int time_col = -1, torque_col = -1;
};

Header read_header(const std::string& path, int line_no, const std::vector<Cell>& cells) {
  Header h;
  h.line = line_no;
  h.cells = cells.size();
  std::string names;
  for (std::size_t c = 0; c < cells.size(); ++c) {
    names += (c ? ", " : "") + std::string("'") + cells[c].text + "'";
    for (std::size_t d = 0; d < c; ++d)
      if (lower(cells[d].text) == lower(cells[c].text))
        throw InputError(path, line_no, cells[c].column, cells[c].text,
                         "column appears twice (columns " + std::to_string(d + 1) + " and " +
                             std::to_string(c + 1) + ")");
    if (lower(cells[c].text) == lower(kTimeColumn)) h.time_col = static_cast<int>(c);
    if (lower(cells[c].text) == lower(kTorqueColumn)) h.torque_col = static_cast<int>(c);
  }
  const bool semicolons = cells.size() == 1 && cells[0].text.find(';') != std::string::npos;
  for (auto [name, col] : {std::pair<const char*, int>{kTimeColumn, h.time_col},
                           std::pair<const char*, int>{kTorqueColumn, h.torque_col}})
    if (col < 0)
      throw InputError(path, line_no, 1, name,
                       std::string("missing column '") + name +
                           "' (names are matched case-insensitively); the header has " + names +
                           (semicolons ? ": cells must be separated by ',' (not ';')" : ""));
  return h;
}

/// A data row must have as many cells as the header.
void check_row_length(const std::string& path, int line_no, const std::vector<Cell>& cells,
                      const Header& h) {
  if (cells.size() <= h.cells) return;
  throw InputError(path, line_no, cells[h.cells].column, "",
                   "the row has " + std::to_string(cells.size()) + " cells but the header has " +
                       std::to_string(h.cells) +
                       " (a decimal comma? write numbers with '.' as the decimal point)");
}

class CsvTorque final : public TorqueSignal {
 public:
  CsvTorque(std::string path, std::vector<double> t, std::vector<double> torque)
      : path_(std::move(path)), t_(std::move(t)), torque_(std::move(torque)) {}

  double value(double t) const override {
    if (std::isnan(t)) return t;
    if (t <= t_.front()) return torque_.front();
    if (t >= t_.back()) return torque_.back();
    const std::size_t i =
        static_cast<std::size_t>(std::upper_bound(t_.begin(), t_.end(), t) - t_.begin());
    const double s = (t - t_[i - 1]) / (t_[i] - t_[i - 1]);
    return torque_[i - 1] + s * (torque_[i] - torque_[i - 1]);
  }
  std::string describe() const override {
    std::ostringstream s;
    s << std::setprecision(6) << "torque from '" << path_ << "': " << t_.size()
      << " samples, t from " << t_.front() << " to " << t_.back() << " s";
    return s.str();
  }

 private:
  std::string path_;
  std::vector<double> t_, torque_;
};

}  // namespace

std::unique_ptr<TorqueSignal> csv_torque(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, "", "cannot open the torque file for reading");

  std::string line;
  int line_no = 0;
  Header header;
  std::vector<double> t, torque;
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line_no == 1 && line.rfind("\xEF\xBB\xBF", 0) == 0) line.erase(0, 3);  // UTF-8 BOM
    check_text(path, line_no, line);
    const std::string content = trim(line);
    if (content.empty() || content[0] == '#') continue;
    const std::vector<Cell> cells = split_cells(line);
    if (header.line == 0) {
      header = read_header(path, line_no, cells);
      continue;
    }

    double row[2] = {0, 0};
    int k = 0;
    for (auto [name, col] : {std::pair<const char*, int>{kTimeColumn, header.time_col},
                             std::pair<const char*, int>{kTorqueColumn, header.torque_col}}) {
      const std::size_t c = static_cast<std::size_t>(col);
      if (c >= cells.size())
        throw InputError(path, line_no, static_cast<int>(line.size()) + 1, name,
                         "missing value: the row has " + std::to_string(cells.size()) +
                             " cells, the column is number " + std::to_string(c + 1));
      const std::string why = parse_number(cells[c].text, row[k]);
      if (!why.empty()) throw InputError(path, line_no, cells[c].column, name, why);
      ++k;
    }
    if (cells.size() < header.cells)
      throw InputError(path, line_no, static_cast<int>(line.size()) + 1, "",
                       "missing value: the row has " + std::to_string(cells.size()) +
                           " cells but the header has " + std::to_string(header.cells));
    check_row_length(path, line_no, cells, header);
    if (!t.empty() && !(row[0] > t.back())) {
      std::ostringstream why;
      why << std::setprecision(10) << "time must increase strictly: " << row[0] << " s follows "
          << t.back() << " s";
      throw InputError(path, line_no, cells[static_cast<std::size_t>(header.time_col)].column,
                       kTimeColumn, why.str());
    }
    t.push_back(row[0]);
    torque.push_back(row[1]);
  }
  if (in.bad()) throw InputError(path, line_no, "", "read error");
  if (header.line == 0)
    throw InputError(path, 1, 1, "",
                     "no header line (expected columns time_s and torque_Nm); the file is empty "
                     "or holds only comments");
  if (t.empty())
    throw InputError(path, header.line, 1, "", "no data rows after the header (need at least 1)");
  return std::make_unique<CsvTorque>(path, std::move(t), std::move(torque));
}

}  // namespace hygear::excitation
