#pragma once
// CSV tables with a header naming each quantity and its unit. Rows go to "<path>.part"
// (output/atomic_file.hpp); close() renames it into place, so a reader never sees a
// half-written table. A failed write throws OutputError at the row it happened in (a full disk
// stops a long run early) and leaves no table in place. The destructor closes a table that an
// exception left open (the rows written so far stay valid), unless writing had failed.
#include <string>
#include <vector>

#include "output/atomic_file.hpp"

namespace hygear::output {

class CsvWriter {
 public:
  CsvWriter(std::string path, const std::vector<std::string>& header);
  ~CsvWriter();
  CsvWriter(const CsvWriter&) = delete;
  CsvWriter& operator=(const CsvWriter&) = delete;

  void row(const std::vector<double>& values);
  /// A row whose first cells are text (names; quoted when they hold commas, quotes or line
  /// breaks) and the rest numbers.
  void row(const std::vector<std::string>& labels, const std::vector<double>& values);
  void close();

 private:
  std::string path_;
  AtomicFile file_;
  std::ostream& out_;
  std::size_t columns_;
  std::string line_;  ///< the row being formatted
  bool closed_ = false;
};

/// A text cell as CSV (RFC 4180 quoting when needed).
std::string quote_cell(const std::string& text);

/// A number as printf("%.10g") writes it ("nan" for NaN, "inf", "-inf"); the tenth digit may
/// differ by one in rare near-ties (see csv_writer.cpp).
std::string format_number(double v);
/// The same into buf; returns the number of characters (no terminating zero).
std::size_t format_number(double v, char (&buf)[32]);

}  // namespace hygear::output
