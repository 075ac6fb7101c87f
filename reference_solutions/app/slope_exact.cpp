// slope-exact: writes a scene's exact reference solution as JSON, for the report and scripts.
//   slope-exact column SCENE [--out FILE] [--points N] [--set key=value ...]
//   slope-exact published [--out FILE]     the published reference values (published_values.h)
// Output: {"case": "gravity_column", "unit_weight", "top", "base", "poisson_ratio", "plane",
//          "k0", "formula", "profile": {"y", "sigma_xx", "sigma_yy", "sigma_zz"}} (SI units).
// Exit codes: 0 written, 2 bad input (one line naming the file and key).
#include "published_values.h"
#include "reference_solutions.h"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <fstream>
#include <iostream>

namespace {

// Writes `j` to `out` (standard output when empty) atomically; 0, or 2 when it cannot.
int write(const std::string& out, const nlohmann::json& j) {
  if (out.empty()) {
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  const std::string tmp = out + ".tmp";
  std::ofstream f(tmp);
  if (!(f << j.dump(2) << "\n")) {
    std::fprintf(stderr, "slope-exact: %s: cannot write the output file\n", out.c_str());
    return 2;
  }
  f.close();
  std::rename(tmp.c_str(), out.c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"slope-exact: exact reference solutions of a scene, as JSON"};
  app.require_subcommand(1);
  std::string scene_path, out;
  std::vector<std::string> overrides;
  int points = 51;
  CLI::App* column = app.add_subcommand("column", "the gravity column's exact stresses");
  column->add_option("scene", scene_path, "scene file (TOML)")->required();
  column->add_option("--out", out, "output file (default: standard output)");
  column->add_option("--points", points, "points of the profile")->check(CLI::Range(2, 100000));
  column->add_option("--set", overrides, "override a scene key");
  CLI::App* published = app.add_subcommand("published", "the published reference values, with sources");
  published->add_option("--out", out, "output file (default: standard output)");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help
    std::string what = e.what();  // one line (docs/input_validation.md)
    for (char& ch : what)
      if (ch == '\n') ch = ' ';
    std::fprintf(stderr, "slope-exact: <usage>: %s (see slope-exact --help)\n", what.c_str());
    return 2;
  }
  if (published->parsed()) {
    nlohmann::json values = nlohmann::json::object();
    for (const slope::published::Value& v : slope::published::all)
      values[v.key] = {{"value", v.value}, {"source", v.source}};
    for (const slope::published::Value& v : slope::published::benchmark_suite)
      values[v.key] = {{"value", v.value}, {"source", v.source}};
    return write(out, {{"case", "published"}, {"values", values}});
  }
  slope::Scene scene;
  try {
    scene = slope::read_scene(scene_path, overrides);
  } catch (const slope::SceneError& e) {
    std::fprintf(stderr, "%s\n", e.what());  // FILE: KEY: message
    return 2;
  }
  const slope::exact::GravityColumn c(scene);
  nlohmann::json y = nlohmann::json::array(), sxx = y, syy = y, szz = y;
  for (int k = 0; k < points; ++k) {
    const double yk = c.base + c.height() * k / (points - 1);
    const slope::exact::Stress s = c.stress(yk);
    y.push_back(yk);
    sxx.push_back(s.xx);
    syy.push_back(s.yy);
    szz.push_back(s.zz);
  }
  const nlohmann::json j = {
      {"case", "gravity_column"},
      {"scene", scene.name},
      {"formula", "sigma_yy = -gamma (top - y), sigma_xx = K0 sigma_yy, "
                  "sigma_zz = nu (sigma_xx + sigma_yy) (plane strain) or 0 (plane stress)"},
      {"unit_weight", c.unit_weight},
      {"top", c.top},
      {"base", c.base},
      {"poisson_ratio", c.poisson_ratio},
      {"plane", slope::to_string(c.plane)},
      {"k0", c.k0},
      {"profile", {{"y", y}, {"sigma_xx", sxx}, {"sigma_yy", syy}, {"sigma_zz", szz}}}};
  return write(out, j);
}
