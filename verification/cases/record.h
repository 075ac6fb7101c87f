// Verification records: one JSON file per measured figure, for the suite's report.
//
// A record says what was measured against what: case, metric, measured value, tolerance and
// how it is applied (max / min / range), the reference (exact / published with citation /
// the other solver), verdict, resolution and wall time. Written to SLOPE_RECORDS (a build
// folder) as <case>__<metric>.json, and printed as one line, so every test shows its figure.
#pragma once

#include <string>

namespace verification {

struct Record {
  std::string case_name;
  std::string metric;
  double value = 0.0;
  // Pass when value <= upper (kind "max"), value >= lower ("min"), lower <= value <= upper ("range").
  std::string kind = "max";
  double lower = 0.0, upper = 0.0;
  std::string reference;   // e.g. "exact: sigma_yy = -rho g (H - y)"
  std::string resolution;  // e.g. "dx = 0.04 m"
  double wall_time_s = 0.0;
  bool passed() const;
};

// Prints the record and writes it; returns passed().
bool write_record(const Record& r);
// Writes the record and fails the running GoogleTest test when its verdict is FAIL, so that a
// record and its test always say the same thing. Every verification case records through it.
void expect_record(const Record& r);

}  // namespace verification
