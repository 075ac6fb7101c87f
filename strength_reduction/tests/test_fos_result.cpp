// fos.json: the one schema of both solvers (docs/fos.md), from a search result built by hand.
#include "fos_result.h"

#include <gtest/gtest.h>

#include <cmath>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

namespace {

slope::srm::SrfRun run(double srf, bool failed, double delta, std::vector<slope::Vec2> surface = {}) {
  slope::srm::SrfRun r;
  r.srf = srf;
  r.failed = failed;
  r.normalised_displacement = delta;
  r.displacement = 1e-3 * delta;
  r.wall_time_s = 1.0;
  r.failure_surface = std::move(surface);
  r.details = {{"steps", 42}};
  return r;
}

slope::Scene scene() {
  slope::Scene s;
  s.name = "model";
  s.file = "model.toml";
  s.feature_point = {1.0, 2.0};
  s.strength_reduction.min = 1.0;
  s.strength_reduction.max = 2.0;
  return s;
}

}  // namespace

TEST(FosResult, BracketedSearchHasEveryField) {
  slope::srm::SearchResult r;
  r.bracketed = true;
  r.stable = 1.3;
  r.failed = 1.4;
  r.fos = 1.35;
  r.runs = {run(1.4, true, 9.0, {{0, 0}, {1, 1}}), run(1.3, false, 0.5), run(1.5, true, 20.0, {{2, 2}})};
  slope::srm::SolverInfo info;
  info.solver = "sph";
  info.batch = 2;
  info.resolution = {{"dx", 0.5}};
  info.details = {{"particles", 100}};
  const nlohmann::json j = slope::srm::fos_json(scene(), info, r, 12.5);
  EXPECT_EQ(j["schema"], slope::srm::kFosSchema);
  EXPECT_EQ(j["solver"], "sph");
  EXPECT_EQ(j["status"], "bracketed");
  EXPECT_DOUBLE_EQ(j["fos"].get<double>(), 1.35);
  EXPECT_DOUBLE_EQ(j["bracket"][0].get<double>(), 1.3);
  EXPECT_DOUBLE_EQ(j["bracket"][1].get<double>(), 1.4);
  EXPECT_FALSE(j.contains("message"));
  EXPECT_EQ(j["plan"]["batch"], 2);
  EXPECT_EQ(j["srf_runs"], 3);
  EXPECT_EQ(j["runs"][0]["verdict"], "failed");
  EXPECT_EQ(j["runs"][0]["steps"], 42);  // the solver's own fields, merged
  EXPECT_DOUBLE_EQ(j["runs"][1]["displacement_m"].get<double>(), 0.5e-3);
  // Sorted by SRF, the failure surface from the smallest failed SRF (1.4, not 1.5).
  ASSERT_EQ(j["displacement_vs_srf"].size(), 3u);
  EXPECT_DOUBLE_EQ(j["displacement_vs_srf"][0][0].get<double>(), 1.3);
  EXPECT_DOUBLE_EQ(j["displacement_vs_srf"][2][0].get<double>(), 1.5);
  EXPECT_DOUBLE_EQ(j["failure_surface"]["srf"].get<double>(), 1.4);
  EXPECT_EQ(j["failure_surface"]["points"].size(), 2u);
  EXPECT_EQ(j["details"]["particles"], 100);
  EXPECT_DOUBLE_EQ(j["wall_time_s"].get<double>(), 12.5);
}

TEST(FosResult, UnbracketedSearchSaysWhyAndKeepsNulls) {
  slope::srm::SearchResult r;
  r.stable = 2.0;
  r.message = "stable at every SRF tried up to strength_reduction.max = 2";
  r.runs = {run(2.0, false, 0.1)};
  const nlohmann::json j = slope::srm::fos_json(scene(), {}, r, 1.0);
  EXPECT_EQ(j["status"], "not_bracketed");
  EXPECT_TRUE(j["fos"].is_null());
  EXPECT_DOUBLE_EQ(j["bracket"][0].get<double>(), 2.0);
  EXPECT_TRUE(j["bracket"][1].is_null());
  EXPECT_EQ(j["message"], r.message);
  EXPECT_TRUE(j["failure_surface"].is_null());
}

TEST(FosResult, PartialFileIsMarkedRunning) {
  const nlohmann::json j = slope::srm::partial_fos_json(scene(), {}, {run(1.0, false, 0.1)});
  EXPECT_EQ(j["status"], "running");
  EXPECT_TRUE(j["fos"].is_null());
  EXPECT_EQ(j["runs"].size(), 1u);
}

TEST(FosResult, WritesAtomicallyAndNamesAnUnwritablePath) {
  const auto dir = std::filesystem::temp_directory_path() / ("fos_result_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "fos.json").string();
  slope::srm::write_json_atomically(path, {{"a", 1}});
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
  nlohmann::json back;
  std::ifstream(path) >> back;
  EXPECT_EQ(back["a"], 1);
  std::filesystem::remove_all(dir);
  try {
    slope::srm::write_json_atomically((dir / "missing" / "fos.json").string(), {});
    FAIL() << "no exception for a missing directory";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("missing"), std::string::npos) << e.what();
  }
}

TEST(FosResult, EncodedRunDecodesBitForBit) {
  slope::srm::SrfRun r = run(1.2345678901234567, true, 0.1 + 0.2, {{1.0 / 3.0, 2.0 / 7.0}});
  r.details["history"] = {{0.1, 1e-300}, {0.7, 6.02214076e23}};
  const slope::srm::SrfRun back = slope::srm::decode_run(nlohmann::json::parse(slope::srm::encode_run(r).dump()));
  EXPECT_EQ(std::memcmp(&back.srf, &r.srf, sizeof(double)), 0);
  EXPECT_EQ(std::memcmp(&back.normalised_displacement, &r.normalised_displacement, sizeof(double)), 0);
  EXPECT_EQ(back.failed, r.failed);
  ASSERT_EQ(back.failure_surface.size(), 1u);
  EXPECT_EQ(std::memcmp(back.failure_surface[0].data(), r.failure_surface[0].data(), 2 * sizeof(double)), 0);
  EXPECT_EQ(back.details, r.details);
  EXPECT_TRUE(std::isnan(back.indicator));  // none given: none back
  r.indicator = 1.0 / 3.0 - 0.5;
  const slope::srm::SrfRun with = slope::srm::decode_run(nlohmann::json::parse(slope::srm::encode_run(r).dump()));
  EXPECT_EQ(std::memcmp(&with.indicator, &r.indicator, sizeof(double)), 0);
}
