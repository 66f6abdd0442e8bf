// Mesh errors, torque signals (incl. CSV input and its errors) and the generator law
// (src/excitation/loads_in_time.hpp).
#include <catch2/catch.hpp>

#include "core/types.hpp"

#include <unistd.h>
#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include "core/errors.hpp"
#include "excitation/loads_in_time.hpp"

using namespace hygear::excitation;
using Catch::Contains;
namespace fs = std::filesystem;

using hygear::kPi;

namespace {

// A CSV file in the temp directory, removed when the test is done.
class TempCsv {
 public:
  explicit TempCsv(const std::string& text) {
    static std::atomic<int> counter{0};
    path_ = fs::temp_directory_path() / ("hygear-excitation-" + std::to_string(::getpid()) + "-" +
                                         std::to_string(counter++) + ".csv");
    std::ofstream(path_, std::ios::binary) << text;
  }
  ~TempCsv() {
    std::error_code ec;
    fs::remove(path_, ec);
  }
  TempCsv(const TempCsv&) = delete;
  TempCsv& operator=(const TempCsv&) = delete;
  std::string path() const { return path_.string(); }

 private:
  fs::path path_;
};

// The InputError thrown by csv_torque on `text` (fails the test if none is thrown).
hygear::InputError csv_error(const TempCsv& file) {
  try {
    (void)csv_torque(file.path());
  } catch (const hygear::InputError& e) {
    return e;
  }
  FAIL("expected hygear::InputError for " << file.path());
  return hygear::InputError("", 0, "", "unreachable");
}

}  // namespace

TEST_CASE("a harmonic error is its mean plus a phased sine of the mesh angle",
          "[excitation][loads]") {
  const HarmonicError e{1e-6, 5e-6, kPi / 6};
  CHECK(e.value(kPi / 3) == Approx(6e-6).epsilon(1e-14));       // sin(pi/2) = 1
  CHECK(e.value(-kPi / 6) == Approx(1e-6).epsilon(1e-14));      // sin 0 = 0
  CHECK(e.value(4 * kPi / 3) == Approx(-4e-6).epsilon(1e-14));  // sin(3 pi / 2) = -1
  CHECK(HarmonicError{}.value(1.0) == 0.0);
}

TEST_CASE("the rate of a harmonic error matches a finite difference in time",
          "[excitation][loads]") {
  const HarmonicError e{2e-6, 7e-6, 0.4};
  const double omega = 150.0, theta0 = 0.3;  // theta(t) = omega t + theta0
  for (double t : {0.0, 0.0013, 0.021, 0.5}) {
    const double h = 1e-7;
    const double fd =
        (e.value(omega * (t + h) + theta0) - e.value(omega * (t - h) + theta0)) / (2 * h);
    INFO("t = " << t);
    CHECK(e.rate(omega * t + theta0, omega) == Approx(fd).epsilon(1e-6));
  }
  CHECK(e.rate(1.0, 0.0) == 0.0);
}

TEST_CASE("a constant torque holds its value at all times", "[excitation][loads]") {
  const auto s = constant_torque(-1.5e6);
  CHECK(s->value(0) == -1.5e6);
  CHECK(s->value(123.4) == -1.5e6);
  CHECK(s->value(-5) == -1.5e6);
  CHECK_THAT(s->describe(), Contains("constant torque -1.5e+06 N m"));
  REQUIRE_THROWS_WITH(constant_torque(std::nan("")), Contains("got nan"));
  REQUIRE_THROWS_AS(constant_torque(INFINITY), std::invalid_argument);
}

TEST_CASE("a sinusoidal torque oscillates about its mean at the given frequency and phase",
          "[excitation][loads]") {
  const auto s = sinusoidal_torque(1000, 200, 2.0, 0);
  CHECK(s->value(0) == Approx(1000));
  CHECK(s->value(0.125) == Approx(1200));  // 2 pi 2 0.125 = pi / 2
  CHECK(s->value(0.375) == Approx(800));   // 3 pi / 2
  CHECK(s->value(0.5) == Approx(1000).margin(1e-9));
  CHECK(sinusoidal_torque(1000, 200, 2.0, kPi / 2)->value(0) == Approx(1200));
  CHECK(sinusoidal_torque(10, 3, 0, kPi / 6)->value(99) == Approx(11.5));  // 0 Hz: constant
  CHECK_THAT(s->describe(), Contains("2 Hz"));
  REQUIRE_THROWS_WITH(sinusoidal_torque(1000, 200, -1, 0), Contains("got -1 Hz"));
  REQUIRE_THROWS_AS(sinusoidal_torque(std::nan(""), 200, 1, 0), std::invalid_argument);
  REQUIRE_THROWS_AS(sinusoidal_torque(0, 200, 1, INFINITY), std::invalid_argument);
}

TEST_CASE("a CSV torque interpolates linearly between its samples", "[excitation][loads][csv]") {
  // Case-insensitive names, an extra column, comments, blank lines, CRLF, spaces.
  const TempCsv f(
      "# torque history\r\n"
      "\r\n"
      " Time_S , speed_rpm, TORQUE_nm\r\n"
      "0, 1500, 100\r\n"
      "   # a comment between rows\n"
      "1.0, 1500, 300\n"
      "\n"
      "3, 1490, 2e2\n");
  const auto s = csv_torque(f.path());
  CHECK(s->value(0) == Approx(100));
  CHECK(s->value(0.5) == Approx(200));
  CHECK(s->value(1) == Approx(300));
  CHECK(s->value(2) == Approx(250));
  CHECK(s->value(2.5) == Approx(225));
  CHECK(s->value(3) == Approx(200));
  CHECK_THAT(s->describe(), Contains("3 samples"));
}

TEST_CASE("a CSV torque holds its end values outside the sampled time",
          "[excitation][loads][csv]") {
  const TempCsv f("time_s,torque_Nm\n0.5,-10\n1.5,30\n");
  const auto s = csv_torque(f.path());
  CHECK(s->value(-100) == -10);
  CHECK(s->value(0.5) == -10);
  CHECK(s->value(1.5) == 30);
  CHECK(s->value(1e9) == 30);
  CHECK(std::isnan(s->value(std::nan(""))));
  // A single row is a constant (columns in any order).
  const TempCsv one("torque_Nm,time_s\n42,7\n");
  const auto c = csv_torque(one.path());
  CHECK(c->value(0) == 42);
  CHECK(c->value(100) == 42);
}

TEST_CASE("a missing CSV torque file is an input error naming the file",
          "[excitation][loads][csv]") {
  const std::string path = (fs::temp_directory_path() / "hygear-no-such-torque.csv").string();
  try {
    (void)csv_torque(path);
    FAIL("expected hygear::InputError");
  } catch (const hygear::InputError& e) {
    CHECK(e.file() == path);
    CHECK(e.line() == 0);
    CHECK(e.key().empty());
    CHECK_THAT(e.what(), Contains("cannot open"));
  }
}

TEST_CASE("a CSV torque file without a required column is an input error naming the column",
          "[excitation][loads][csv]") {
  const TempCsv f("# header next\ntime_s,torque\n0,1\n");
  const auto e = csv_error(f);
  CHECK(e.file() == f.path());
  CHECK(e.line() == 2);
  CHECK(e.key() == "torque_Nm");
  CHECK_THAT(e.what(), Contains("missing column 'torque_Nm'") && Contains("'torque'"));

  const TempCsv g("t,torque_Nm\n0,1\n");
  CHECK(csv_error(g).key() == "time_s");

  const TempCsv dup("time_s,torque_Nm,TIME_S\n0,1,2\n");
  CHECK_THAT(csv_error(dup).what(), Contains("column appears twice"));
}

TEST_CASE("a non-numeric CSV cell is an input error with its line number and column",
          "[excitation][loads][csv]") {
  const TempCsv f("time_s,torque_Nm\n0,1\n\n1,abc\n");
  const auto e = csv_error(f);
  CHECK(e.line() == 4);
  CHECK(e.key() == "torque_Nm");
  CHECK_THAT(e.what(), Contains("'abc' is not a finite number"));

  for (const char* bad : {"1.5x", "", "nan", "inf", "--1", "0x10"}) {
    INFO("cell '" << bad << "'");
    const TempCsv g(std::string("torque_Nm,time_s\n3,0\n4,") + bad + "\n");
    const auto err = csv_error(g);
    CHECK(err.line() == 3);
    CHECK(err.key() == "time_s");
  }
  // A row that is too short.
  const TempCsv s("time_s,x,torque_Nm\n0,1\n");
  const auto short_row = csv_error(s);
  CHECK(short_row.line() == 2);
  CHECK(short_row.key() == "torque_Nm");
  CHECK_THAT(short_row.what(), Contains("missing value"));
}

TEST_CASE("CSV times that do not increase strictly are an input error at the offending line",
          "[excitation][loads][csv]") {
  const TempCsv f("time_s,torque_Nm\n0,1\n1,2\n0.5,3\n");
  const auto e = csv_error(f);
  CHECK(e.line() == 4);
  CHECK(e.key() == "time_s");
  CHECK_THAT(e.what(), Contains("0.5 s follows 1 s"));
  const TempCsv g("time_s,torque_Nm\n0,1\n# repeated\n0,2\n");
  CHECK(csv_error(g).line() == 4);
}

TEST_CASE("a CSV torque file needs a header and at least one data row",
          "[excitation][loads][csv]") {
  const TempCsv empty("");
  CHECK_THAT(csv_error(empty).what(), Contains("no header line"));
  const TempCsv comments("# only\n\n# comments\n");
  CHECK_THAT(csv_error(comments).what(), Contains("no header line"));
  const TempCsv header_only("# c\ntime_s,torque_Nm\n\n");
  const auto e = csv_error(header_only);
  CHECK(e.line() == 2);
  CHECK_THAT(e.what(), Contains("no data rows"));
}

TEST_CASE("the generator torque resists positive rotation and grows with speed",
          "[excitation][loads]") {
  const GeneratorLaw g{1.0e4, 50.0, 150.0};
  CHECK(g.torque(150.0) == -1.0e4);           // rated point
  CHECK(g.torque(160.0) == Approx(-1.05e4));  // -(1e4 + 50 * 10)
  CHECK(g.torque(140.0) == Approx(-0.95e4));
  CHECK((g.torque(151.0) - g.torque(149.0)) / 2.0 == Approx(-50.0));  // slope -c
  const GeneratorLaw constant{8.0e3, 0.0, 100.0};
  CHECK(constant.torque(0.0) == -8.0e3);
  CHECK(constant.torque(500.0) == -8.0e3);
  REQUIRE_THROWS_WITH((GeneratorLaw{1e4, -1, 150}.torque(150)), Contains("got -1 N m s/rad"));
  REQUIRE_THROWS_WITH((GeneratorLaw{-1e4, 1, 150}.torque(150)), Contains("got -10000 N m"));
  REQUIRE_THROWS_AS((GeneratorLaw{1e4, 1, std::nan("")}.validate()), std::invalid_argument);
}
