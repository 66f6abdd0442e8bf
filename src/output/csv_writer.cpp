#include "output/csv_writer.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace hygear::output {

std::string format_number(double v) {
  if (std::isnan(v)) return "nan";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

std::string quote_cell(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string q = "\"";  // RFC 4180: quoted, inner quotes doubled
  for (char c : text) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

CsvWriter::CsvWriter(std::string path, const std::vector<std::string>& header)
    : path_(std::move(path)), file_(path_), out_(file_.stream()), columns_(header.size()) {
  for (std::size_t i = 0; i < header.size(); ++i) out_ << (i ? "," : "") << header[i];
  out_ << '\n';
  file_.check();
}

CsvWriter::~CsvWriter() {
  if (!closed_) {
    try {
      close();
    } catch (...) {
    }
  }
}

void CsvWriter::row(const std::vector<double>& values) {
  row({}, values);
}

void CsvWriter::row(const std::vector<std::string>& labels, const std::vector<double>& values) {
  if (labels.size() + values.size() != columns_)
    throw std::logic_error("CSV row width differs from header in " + path_);
  std::size_t i = 0;
  for (const std::string& l : labels) out_ << (i++ ? "," : "") << quote_cell(l);
  for (double v : values) out_ << (i++ ? "," : "") << format_number(v);
  out_ << '\n';
  file_.check();
}

void CsvWriter::close() {
  if (closed_) return;
  closed_ = true;
  file_.commit();
}

}  // namespace hygear::output
