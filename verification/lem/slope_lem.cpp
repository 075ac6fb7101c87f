// slope-lem SCENE [--out FILE.json] [--set key=value ...]: Bishop's simplified FOS of a slope
// scene with a critical-circle search (docs/lem.md).
// Exit status: 0 done; 1 no admissible slip circle; 2 bad input: a bad scene (slope::SceneError),
// a command-line usage error, or an --out file that cannot be written, one line FILE: KEY: message
// on stderr and nothing written (docs/input_validation.md).
#include "bishop.h"
#include "scene_rules.h"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>

namespace {

nlohmann::json point(const lem::Vec2& p) { return nlohmann::json::array({p[0], p[1]}); }

// `text` on one line (newlines become spaces).
std::string one_line(std::string text) {
  for (char& c : text)
    if (c == '\n' || c == '\r') c = ' ';
  while (!text.empty() && text.back() == ' ') text.pop_back();
  return text;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Bishop simplified limit-equilibrium FOS of a slope scene, with a critical-circle search"};
  std::string scene_path, out_path, free_end = "none";
  std::vector<std::string> overrides;
  int slices = 50;
  double srf = 1.0;
  bool no_cracks = false;
  app.add_option("scene", scene_path, "Scene file (TOML)")->required();
  app.add_option("--out", out_path, "Write the result as JSON to FILE");
  app.add_option("--set", overrides, "Override a scene key, TOML syntax: --set material.cohesion=5e3");
  app.add_option("--slices", slices, "Number of slices per circle")->check(CLI::Range(4, 100000));
  app.add_option("--srf", srf, "Strength reduction factor: c/srf, tan(phi)/srf")->check(CLI::PositiveNumber);
  app.add_option("--free-end", free_end,
                 "Domain ends that are free faces (slip surfaces may end on them): none, left, right, both")
      ->check(CLI::IsMember({"none", "left", "right", "both"}));
  app.add_flag("--no-tension-cracks", no_cracks, "Do not let slip surfaces leave through surface-open cracks");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help
    std::cerr << "slope-lem: <usage>: " << one_line(e.what()) << " (see slope-lem --help)\n";
    return 2;
  }

  slope::Scene scene;
  try {
    scene = slope::read_scene(scene_path, overrides);
    if (!out_path.empty()) slope::check_output_file(out_path);
  } catch (const slope::SceneError& e) {
    std::cerr << one_line(e.what()) << "\n";
    return 2;
  }
  const lem::Slope slope = lem::slope_from_scene(scene);
  lem::SearchOptions opts;
  opts.evaluation.slices = slices;
  opts.evaluation.tension_cracks = !no_cracks;
  opts.evaluation.free_left_end = free_end == "left" || free_end == "both";
  opts.evaluation.free_right_end = free_end == "right" || free_end == "both";
  const lem::SearchResult r = lem::search(slope, opts, srf);
  if (!r.found) {
    std::cerr << scene_path << ": no admissible slip circle (is there a slope?)\n";
    return 1;
  }
  const lem::Evaluation& e = r.critical;
  std::printf("%s: Bishop simplified FOS = %.4f (srf %.4g, %d slices, %d circles evaluated)\n", scene.name.c_str(),
              r.fos, srf, slices, r.evaluations);
  std::printf("critical circle: centre (%.4f, %.4f), radius %.4f; entry (%.4f, %.4f), exit (%.4f, %.4f)%s\n",
              r.circle.centre[0], r.circle.centre[1], r.circle.radius, e.entry[0], e.entry[1], e.exit[0], e.exit[1],
              e.tension_crack >= 0 ? ("; leaves through crack '" + slope.cracks[e.tension_crack].name + "'").c_str()
                                   : "");
  if (!out_path.empty()) {
    nlohmann::json j;
    j["method"] = "bishop_simplified";
    j["scene"] = scene.name;
    j["fos"] = r.fos;
    j["srf"] = srf;
    j["centre"] = point(r.circle.centre);
    j["radius"] = r.circle.radius;
    j["entry"] = point(e.entry);
    j["exit"] = point(e.exit);
    j["direction"] = e.direction;
    j["tension_crack"] = e.tension_crack >= 0 ? nlohmann::json(slope.cracks[e.tension_crack].name) : nlohmann::json();
    j["unit_weight"] = slope.unit_weight;
    j["cohesion"] = slope.cohesion;
    j["friction_angle"] = slope.friction_angle;
    if (slope.layers) {  // a layered scene: the material of each slice's base, and each material
      nlohmann::json mats = nlohmann::json::array(), base = nlohmann::json::array();
      for (const slope::Material& m : slope.layers->materials)
        mats.push_back({{"name", m.name}, {"unit_weight", m.density * std::hypot(scene.gravity[0], scene.gravity[1])},
                        {"cohesion", m.cohesion}, {"friction_angle", m.friction_angle}});
      for (const lem::Slice& sl : e.slices)
        base.push_back(slope.layers->materials[slope.layers->material_at({0.5 * (sl.x_left + sl.x_right), sl.y_base})].name);
      j["materials"] = mats;
      j["slice_base_material"] = base;
    }
    j["free_end"] = free_end;
    j["evaluations"] = r.evaluations;
    j["iterations"] = e.iterations;
    nlohmann::json surf = nlohmann::json::array();
    for (const lem::Vec2& p : e.slip_surface) surf.push_back(point(p));
    j["slip_surface"] = surf;
    nlohmann::json sl = nlohmann::json::array();
    for (const lem::Slice& s : e.slices)
      sl.push_back({{"x_left", s.x_left},
                    {"x_right", s.x_right},
                    {"y_top", s.y_top},
                    {"y_base", s.y_base},
                    {"alpha_deg", s.alpha * 180.0 / 3.14159265358979323846},
                    {"weight", s.weight},
                    {"crack_fraction", s.crack_fraction},
                    {"m_alpha", s.m_alpha}});
    j["slices"] = sl;
    std::ofstream f(out_path);
    f << j.dump(2) << "\n";
    if (!f) {
      std::cerr << out_path << ": --out: cannot write\n";
      return 2;
    }
  }
  return 0;
}
