#include "record.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace verification {

bool Record::passed() const {
  if (kind == "max") return value <= upper;
  if (kind == "min") return value >= lower;
  return value >= lower && value <= upper;
}

bool write_record(const Record& r) {
  const bool ok = r.passed();
  std::string tol;
  if (r.kind == "max") tol = "<= " + std::to_string(r.upper);
  else if (r.kind == "min") tol = ">= " + std::to_string(r.lower);
  else tol = "in [" + std::to_string(r.lower) + ", " + std::to_string(r.upper) + "]";
  std::printf("[record] %-28s %-28s %12.6g  (%s)  %s  [%s; %s]\n", r.case_name.c_str(),
              r.metric.c_str(), r.value, tol.c_str(), ok ? "PASS" : "FAIL", r.resolution.c_str(),
              r.reference.c_str());
  const char* env = std::getenv("SLOPE_RECORDS_DIR");
  const std::filesystem::path dir = env ? env : SLOPE_RECORDS;
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  nlohmann::json j = {{"case", r.case_name},    {"metric", r.metric},
                      {"value", r.value},       {"tolerance", {{"kind", r.kind}, {"lower", r.lower}, {"upper", r.upper}}},
                      {"reference", r.reference}, {"verdict", ok ? "pass" : "fail"},
                      {"resolution", r.resolution}, {"wall_time_s", r.wall_time_s}};
  std::ofstream(dir / (r.case_name + "__" + r.metric + ".json")) << j.dump(2) << "\n";
  return ok;
}

void expect_record(const Record& r) {
  if (!write_record(r))
    ADD_FAILURE() << r.case_name << " / " << r.metric << " = " << r.value << " is outside its tolerance ("
                  << r.kind << ", lower " << r.lower << ", upper " << r.upper << "; reference: " << r.reference << ")";
}

}  // namespace verification
