#include "output/csv_writer.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace hygear::output {

std::string format_number(double v) {
  char buf[32];
  return std::string(buf, format_number(v, buf));
}

namespace {
// Exact powers of ten (every one up to 1e22 is a double).
constexpr double kPow10[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,  1e9,  1e10, 1e11,
                             1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};

// Ten significant digits of a > 0 as an integer in [1e9, 1e10) and the decimal exponent of the
// first; false when the scaling would need a power of ten beyond 1e22 (rare magnitudes).
bool ten_digits(double a, long long& digits, int& exponent) {
  exponent = static_cast<int>(std::floor(std::log10(a)));
  for (int attempt = 0; attempt < 2; ++attempt) {
    const int shift = 9 - exponent;  // a * 10^shift has 10 digits before the point
    if (shift > 22 || shift < -22) return false;
    const double m = shift >= 0 ? a * kPow10[shift] : a / kPow10[-shift];  // one rounding
    digits = std::llround(m);
    if (digits >= 10000000000LL) {
      ++exponent;
      continue;
    }
    if (digits < 1000000000LL) {
      --exponent;
      continue;
    }
    return true;
  }
  if (digits == 10000000000LL) digits /= 10;  // 9.9999999995 rounded up: 1.000000000e(x+1)
  return digits >= 1000000000LL && digits < 10000000000LL;
}
}  // namespace

std::size_t format_number(double v, char (&buf)[32]) {
  if (std::isnan(v)) {
    std::memcpy(buf, "nan", 3);
    return 3;
  }
  // printf("%.10g"): 10 significant digits, trailing zeros dropped, exponential form for
  // exponents below -4 or from 10 on. Done by hand (about 4x faster than std::to_chars with a
  // precision, 10x faster than printf): the time series is most of what a run writes. The
  // tenth digit can differ by one from printf's correctly rounded one when the value lies
  // within 1e-6 of a half unit of it.
  long long digits = 0;
  int exponent = 0;
  const double a = std::fabs(v);
  if (v == 0 || std::isinf(v) || !ten_digits(a, digits, exponent)) {
    const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, 10);
    return static_cast<std::size_t>(r.ptr - buf);
  }
  char d[10];
  for (int i = 9; i >= 0; --i) d[i] = static_cast<char>('0' + digits % 10), digits /= 10;
  int last = 9;  // last significant digit
  while (last > 0 && d[last] == '0') --last;
  std::size_t n = 0;
  if (v < 0) buf[n++] = '-';
  if (exponent < -4 || exponent >= 10) {
    buf[n++] = d[0];
    if (last > 0) {
      buf[n++] = '.';
      for (int i = 1; i <= last; ++i) buf[n++] = d[i];
    }
    buf[n++] = 'e';
    buf[n++] = exponent < 0 ? '-' : '+';
    const int e = std::abs(exponent);
    if (e >= 100) buf[n++] = static_cast<char>('0' + e / 100);
    buf[n++] = static_cast<char>('0' + (e / 10) % 10);
    buf[n++] = static_cast<char>('0' + e % 10);
    return n;
  }
  if (exponent < 0) {
    buf[n++] = '0';
    buf[n++] = '.';
    for (int i = 0; i < -exponent - 1; ++i) buf[n++] = '0';
    for (int i = 0; i <= last; ++i) buf[n++] = d[i];
    return n;
  }
  for (int i = 0; i <= exponent; ++i) buf[n++] = d[i];
  if (last > exponent) {
    buf[n++] = '.';
    for (int i = exponent + 1; i <= last; ++i) buf[n++] = d[i];
  }
  return n;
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
  // The row is formatted into one buffer (reused: no allocation) and written at once.
  line_.clear();
  std::size_t i = 0;
  for (const std::string& l : labels) {
    if (i++) line_ += ',';
    line_ += quote_cell(l);
  }
  char buf[32];
  for (double v : values) {
    if (i++) line_ += ',';
    line_.append(buf, format_number(v, buf));
  }
  line_ += '\n';
  out_.write(line_.data(), static_cast<std::streamsize>(line_.size()));
  file_.check();
}

void CsvWriter::close() {
  if (closed_) return;
  closed_ = true;
  file_.commit();
}

}  // namespace hygear::output
