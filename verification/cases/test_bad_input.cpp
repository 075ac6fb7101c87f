// Bad-input contract of every program that reads a scene (docs/input_validation.md), GoogleTest,
// each program run as a child process:
//   slope-sph, slope-fem, slope-lem given a bad scene, a bad scene file, a command-line usage error
//   or an output path that cannot be written must
//   - exit with code 2,
//   - print exactly one line on stderr, `FILE: KEY: message` (for a usage error FILE is the
//     program and KEY `<usage>`; for an output path FILE is that path and KEY `--out`),
//   - name the offending key in it,
//   - leave the output path untouched (not created, or a pre-existing file unchanged),
//   - answer within 5 s (a parse error takes milliseconds; the bound only catches a program that
//     starts to compute or allocate; every measured time is printed).
// The cases are generated: each scene fault (an override of the Griffiths & Lane scene) is run
// through all three programs, plus per-program file, usage and output cases.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

extern char** environ;

namespace fs = std::filesystem;

namespace {

const fs::path kScenes = SLOPE_SCENES;
const fs::path kWork = SLOPE_BAD_INPUT_WORK;
const fs::path kBase = kScenes / "griffiths_lane_ex1.toml";
constexpr double kTimeBound = 5.0;  // s

enum class Program { sph, fem, lem };

const char* program_name(Program p) {
  return p == Program::sph ? "slope-sph" : (p == Program::fem ? "slope-fem" : "slope-lem");
}

std::string program_exe(Program p) {
  switch (p) {
    case Program::sph: return SLOPE_SPH_EXE;
    case Program::lem: return SLOPE_LEM_EXE;
    case Program::fem:
#ifdef SLOPE_FEM_EXE
      return SLOPE_FEM_EXE;
#else
      return "";
#endif
  }
  return "";
}

struct Case {
  std::string name;
  Program program;
  std::vector<std::string> args;  // "{OUT}" stands for the output path
  std::string prefix;             // the stderr line must start with "PREFIX: " (FILE: KEY)
  fs::path out;                   // output path (a directory for sph/fem, a file for lem)
  bool out_preexists = false;     // out is a file made by the test (then it must stay unchanged)
};

void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Written by a rename: ctest runs the cases in parallel processes, each writing the shared scene
// files at its start, and a file truncated and rewritten in place can be read empty by another
// case (a malformed scene then read as one without scene.name).
void write_text(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  const fs::path tmp = p.string() + ".tmp." + std::to_string(::getpid());
  std::ofstream(tmp) << text;
  fs::rename(tmp, p);
}

struct Outcome {
  int exit_code = -1;
  std::string err;
  double wall_s = 0.0;
};

// Runs exe args with stdout and stderr into files beside the work folder (not in any output path).
Outcome run(const std::string& exe, const std::vector<std::string>& args, const std::string& tag) {
  const fs::path log_dir = kWork / "logs";
  fs::create_directories(log_dir);
  const std::string out_log = (log_dir / (tag + ".stdout")).string(), err_log = (log_dir / (tag + ".stderr")).string();
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, out_log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&fa, 2, err_log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  std::vector<std::string> argv_s{exe};
  argv_s.insert(argv_s.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : argv_s) argv.push_back(a.data());
  argv.push_back(nullptr);
  Outcome r;
  const auto t0 = std::chrono::steady_clock::now();
  pid_t pid = 0;
  if (posix_spawn(&pid, exe.c_str(), &fa, nullptr, argv.data(), environ) == 0) {
    int status = 0;
    waitpid(pid, &status, 0);
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  }
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  posix_spawn_file_actions_destroy(&fa);
  r.err = read_text(err_log);
  return r;
}

std::vector<std::string> non_empty_lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);)
    if (line.find_first_not_of(" \t\r") != std::string::npos) lines.push_back(line);
  return lines;
}

// ---- the cases ------------------------------------------------------------------------------

struct SceneFault {
  const char* name;
  std::vector<std::string> overrides;
  const char* key;
};

// Faults of the scene's content, each an override of the Griffiths & Lane scene (valid for all
// three programs).
const std::vector<SceneFault> kSceneFaults = {
    {"end_time_inf", {"sph.end_time = inf"}, "sph.end_time"},
    {"end_time_huge", {"sph.end_time = 1e300"}, "sph.end_time"},
    {"geostatic_time_inf", {"sph.geostatic_time = inf"}, "sph.geostatic_time"},
    {"youngs_modulus_inf", {"material.youngs_modulus = inf"}, "material.youngs_modulus"},
    {"youngs_modulus_nan", {"material.youngs_modulus = nan"}, "material.youngs_modulus"},
    {"density_inf", {"material.density = inf"}, "material.density"},
    {"cohesion_nan", {"material.cohesion = nan"}, "material.cohesion"},
    {"gravity_nan", {"loading.gravity = [0.0, nan]"}, "loading.gravity"},
    {"gravity_inf", {"loading.gravity = [-inf, -10.0]"}, "loading.gravity"},
    {"cfl_tiny", {"sph.cfl = 1e-300"}, "sph.cfl"},
    {"end_time_beyond_reach", {"sph.end_time = 1e4", "material.youngs_modulus = 1e13"}, "sph.end_time"},
    {"initial_velocity_nan", {"loading.initial_velocity = [nan, 0.0]"}, "loading.initial_velocity"},
    {"initial_velocity_huge", {"loading.initial_velocity = [0.0, -2e4]"}, "loading.initial_velocity"},
    {"srf_inf", {"strength_reduction.srf = inf"}, "strength_reduction.srf"},
    {"srf_max_inf", {"strength_reduction.max = inf"}, "strength_reduction.max"},
    {"polygon_vertex_inf", {"geometry.polygon = [[0.0, 0.0], [32.0, 0.0], [12.0, inf], [0.0, 10.0]]"},
     "geometry.polygon"},
    {"polygon_vertex_nan", {"geometry.polygon = [[0.0, 0.0], [32.0, 0.0], [12.0, nan], [0.0, 10.0]]"},
     "geometry.polygon"},
    {"polygon_self_intersecting", {"geometry.polygon = [[0.0, 0.0], [32.0, 0.0], [0.0, 10.0], [12.0, 10.0]]"},
     "geometry.polygon"},
    {"polygon_repeated_vertex",
     {"geometry.polygon = [[0.0, 0.0], [32.0, 0.0], [12.0, 10.0], [0.0, 10.0], [0.0, 0.0]]"}, "geometry.polygon"},
    {"polygon_two_vertices", {"geometry.polygon = [[0.0, 0.0], [32.0, 0.0]]"}, "geometry.polygon"},
    {"polygon_zero_area", {"geometry.polygon = [[0.0, 0.0], [16.0, 5.0], [32.0, 10.0]]"}, "geometry.polygon"},
    {"polygon_sliver_thinner_than_dx",
     {"wall = []", "geometry.polygon = [[0.0, 0.0], [32.0, 10.0], [31.95, 10.0]]",
      "geometry.feature_point = [32.0, 10.0]"},
     "sph.dx"},
    {"dx_billions_of_particles", {"sph.dx = 1e-5"}, "sph.dx"},
    {"dx_nan", {"sph.dx = nan"}, "sph.dx"},
    {"progress_every_int64", {"sph.progress_every = 4294967297"}, "sph.progress_every"},
    {"output_interval_tiny", {"sph.output_interval = 1e-12"}, "sph.output_interval"},
    {"checkpoint_interval_negative", {"sph.checkpoint_interval = -1"}, "sph.checkpoint_interval"},
    {"max_particles_zero", {"sph.max_particles = 0"}, "sph.max_particles"},
    {"wall_viscosity_negative", {"sph.wall_viscosity_alpha = -0.5"}, "sph.wall_viscosity_alpha"},
    {"crack_faces_unknown", {"sph.crack_faces = \"glued\""}, "sph.crack_faces"},
    {"fem_degree_int64", {"fem.degree = 4294967298"}, "fem.degree"},
    {"fem_max_iterations_int64_min", {"fem.max_iterations = -9223372036854775808"}, "fem.max_iterations"},
    {"fem_load_steps_int32_overflow", {"fem.load_steps = 2147483648"}, "fem.load_steps"},
    {"fem_element_size_inf", {"fem.element_size = inf"}, "fem.element_size"},
    {"crack_end_nan", {"crack = [{from = [nan, 5.0], to = [5.0, 8.0], width = 0.1}]"}, "crack[0].from"},
    {"wall_extend_inf", {"wall = [{from = [0.0, 0.0], to = [32.0, 0.0], extend = [inf, 0.0]}]"}, "wall[0].extend"},
    {"feature_point_inf", {"geometry.feature_point = [inf, 10.0]"}, "geometry.feature_point"},
    // Materials by region (docs/scenes.md): each fault names the region or material key.
    {"region_unknown_material",
     {"material = [{name = 'upper', model = 'drucker_prager', density = 2000.0, youngs_modulus = 1.0e8, poisson_ratio = 0.3, cohesion = 1.0e4, friction_angle = 20.0}, {name = 'lower', model = 'drucker_prager', density = 2000.0, youngs_modulus = 1.0e8, poisson_ratio = 0.3, cohesion = 2.0e4, friction_angle = 20.0}]", "region = [{material = 'upper', bottom = [[0.0, 4.0], [32.0, 4.0]]}, {material = 'clay', top = [[0.0, 4.0], [32.0, 4.0]]}]"},
     "region[1].material"},
    {"regions_overlap",
     {"material = [{name = 'upper', model = 'drucker_prager', density = 2000.0, youngs_modulus = 1.0e8, poisson_ratio = 0.3, cohesion = 1.0e4, friction_angle = 20.0}, {name = 'lower', model = 'drucker_prager', density = 2000.0, youngs_modulus = 1.0e8, poisson_ratio = 0.3, cohesion = 2.0e4, friction_angle = 20.0}]", "region = [{material = 'upper', bottom = [[0.0, 4.0], [32.0, 4.0]]}, {material = 'lower', top = [[0.0, 5.0], [32.0, 5.0]]}]"},
     "region[1]"},
    {"regions_leave_a_gap",
     {"material = [{name = 'upper', model = 'drucker_prager', density = 2000.0, youngs_modulus = 1.0e8, poisson_ratio = 0.3, cohesion = 1.0e4, friction_angle = 20.0}, {name = 'lower', model = 'drucker_prager', density = 2000.0, youngs_modulus = 1.0e8, poisson_ratio = 0.3, cohesion = 2.0e4, friction_angle = 20.0}]", "region = [{material = 'upper', bottom = [[0.0, 5.0], [32.0, 5.0]]}, {material = 'lower', top = [[0.0, 4.0], [32.0, 4.0]]}]"},
     "region"},
    {"region_outside_domain",
     {"material = [{name = 'upper', model = 'drucker_prager', density = 2000.0, youngs_modulus = 1.0e8, poisson_ratio = 0.3, cohesion = 1.0e4, friction_angle = 20.0}, {name = 'lower', model = 'drucker_prager', density = 2000.0, youngs_modulus = 1.0e8, poisson_ratio = 0.3, cohesion = 2.0e4, friction_angle = 20.0}]", "region = [{material = 'upper', polygon = [[0.0, 0.0], [40.0, 0.0], [0.0, 10.0]]}, {material = 'lower', top = [[0.0, 4.0], [32.0, 4.0]]}]"},
     "region[0].polygon"},
    {"region_band_short",
     {"material = [{name = 'upper', model = 'drucker_prager', density = 2000.0, youngs_modulus = 1.0e8, poisson_ratio = 0.3, cohesion = 1.0e4, friction_angle = 20.0}, {name = 'lower', model = 'drucker_prager', density = 2000.0, youngs_modulus = 1.0e8, poisson_ratio = 0.3, cohesion = 2.0e4, friction_angle = 20.0}]", "region = [{material = 'upper', bottom = [[0.0, 4.0], [20.0, 4.0]]}, {material = 'lower', top = [[0.0, 4.0], [32.0, 4.0]]}]"},
     "region[0].bottom"},
    {"region_without_named_materials",
     {"region = [{material = 'material', bottom = [[0.0, 4.0], [32.0, 4.0]]}]"},
     "region"},
    {"materials_without_regions",
     {"material = [{name = 'upper', model = 'drucker_prager', density = 2000.0, youngs_modulus = 1.0e8, poisson_ratio = 0.3, cohesion = 1.0e4, friction_angle = 20.0}, {name = 'lower', model = 'drucker_prager', density = 2000.0, youngs_modulus = 1.0e8, poisson_ratio = 0.3, cohesion = 2.0e4, friction_angle = 20.0}]"},
     "region"},
    {"material_duplicate_name",
     {"material = [{name = 'upper', model = 'drucker_prager', density = 2000.0, youngs_modulus = 1.0e8, poisson_ratio = 0.3, cohesion = 1.0e4, friction_angle = 20.0}, {name = 'upper', model = 'drucker_prager', density = 2000.0, youngs_modulus = 1.0e8, poisson_ratio = 0.3, cohesion = 2.0e4, friction_angle = 20.0}]"},
     "material[1].name"},
};

std::vector<std::string> with_out(Program p, std::vector<std::string> args) {
  args.push_back("--out");
  args.push_back("{OUT}");
  if (p == Program::sph) args.push_back("--quiet");
  return args;
}

fs::path out_for(Program p, const std::string& name) {
  return p == Program::lem ? kWork / "out" / (name + ".json") : kWork / "out" / name;
}

std::vector<Case> make_cases() {
  std::vector<Case> cases;
  std::vector<Program> programs{Program::sph, Program::lem};
  if (!program_exe(Program::fem).empty()) programs.insert(programs.begin() + 1, Program::fem);
  const fs::path files = kWork / "scenes";
  const std::string base = kBase.string();

  for (Program p : programs) {
    const std::string tag = p == Program::sph ? "sph" : (p == Program::fem ? "fem" : "lem");
    auto add = [&](const std::string& name, std::vector<std::string> args, const std::string& prefix) {
      Case c;
      c.name = tag + "_" + name;
      c.program = p;
      c.args = with_out(p, std::move(args));
      c.prefix = prefix;
      c.out = out_for(p, c.name);
      cases.push_back(c);
    };
    auto scene_args = [&](const std::string& scene, const std::vector<std::string>& overrides) {
      std::vector<std::string> a;
      if (p != Program::lem) a.push_back("run");
      a.push_back(scene);
      for (const std::string& o : overrides) {
        a.push_back("--set");
        a.push_back(o);
      }
      return a;
    };
    // Scene content.
    for (const SceneFault& f : kSceneFaults) add(f.name, scene_args(base, f.overrides), base + ": " + f.key);
    // Program-specific rules: the FEM cell ceiling, slope-sph's factor-of-safety needs.
    if (p == Program::fem) {
      add("element_size_too_many_cells", scene_args(base, {"fem.element_size = 0.001"}), base + ": fem.element_size");
      add("fos_elastic_material", {"fos", base, "--set", "material.model = 'elastic'"}, base + ": material.model");
    }
    if (p == Program::sph) {
      add("fos_no_geostatic_stage", {"fos", base, "--set", "sph.geostatic_time = 0.0"}, base + ": sph.geostatic_time");
      add("usage_threads_not_a_number", {"run", base, "--threads", "many"}, std::string("slope-sph: <usage>"));
    }
    // The scene file itself.
    const std::string dir = (files / "a_directory.toml").string(), missing = (files / "missing.toml").string(),
                      malformed = (files / "malformed.toml").string(), empty = (files / "empty.toml").string();
    add("scene_is_directory", scene_args(dir, {}), dir + ": <file>");
    add("scene_is_dev_zero", scene_args("/dev/zero", {}), "/dev/zero: <file>");
    add("scene_missing", scene_args(missing, {}), missing + ": <file>");
    add("scene_malformed", scene_args(malformed, {}), malformed + ": <syntax>");
    add("scene_empty", scene_args(empty, {}), empty + ": scene.name");
    add("override_malformed", scene_args(base, {"sph.dx = = 1"}), base + ": --set 'sph.dx = = 1'");
    // Command-line usage.
    const std::string usage = std::string(program_name(p)) + ": <usage>";
    if (p != Program::lem) {
      add("usage_unknown_subcommand", {"simulate", base}, usage);
      add("usage_missing_scene", {"run"}, usage);
      Case c;  // --out missing: nothing to check on disk but the line and the code
      c.name = tag + "_usage_missing_out";
      c.program = p;
      c.args = {"run", base};
      c.prefix = usage;
      c.out = out_for(p, c.name);
      cases.push_back(c);
    } else {
      add("usage_missing_scene", {}, usage);
      add("usage_slices_out_of_range", {base, "--slices", "2"}, usage);
      add("usage_free_end_unknown", {base, "--free-end", "middle"}, usage);
    }
    add("usage_unknown_option", scene_args(base, {}) /* + --bogus below */, usage);
    cases.back().args.push_back("--bogus");
    // Output paths: below a regular file (cannot be created).
    {
      Case c;
      c.name = tag + "_out_below_a_file";
      c.program = p;
      c.args = scene_args(base, {});
      c.out = files / "a_file" / (p == Program::lem ? "fos.json" : "out");
      c.args.push_back("--out");
      c.args.push_back(c.out.string());
      c.prefix = c.out.string() + ": --out";
      cases.push_back(c);
    }
    if (p != Program::lem) {
      Case c;  // --out is an existing regular file
      c.name = tag + "_out_is_a_file";
      c.program = p;
      c.args = with_out(p, scene_args(base, {}));
      c.out = kWork / "out" / (c.name + ".txt");
      c.out_preexists = true;
      c.prefix = c.out.string() + ": --out";
      cases.push_back(c);
    } else {
      Case c;  // --out FILE in a folder that does not exist
      c.name = tag + "_out_folder_missing";
      c.program = p;
      c.args = with_out(p, scene_args(base, {}));
      c.out = kWork / "out" / "no_such_folder" / "fos.json";
      c.prefix = c.out.string() + ": --out";
      cases.push_back(c);
      Case d;  // --out names a directory
      d.name = tag + "_out_is_a_directory";
      d.program = p;
      d.args = with_out(p, scene_args(base, {}));
      d.out = files / "a_directory.toml";
      d.out_preexists = true;
      d.prefix = d.out.string() + ": --out";
      cases.push_back(d);
    }
  }
  return cases;
}

// The scene files and paths the cases use.
void prepare_work() {
  static bool done = false;
  if (done) return;
  done = true;
  const fs::path files = kWork / "scenes";
  fs::create_directories(files / "a_directory.toml");
  write_text(files / "malformed.toml", "[scene\nname = 1\n");
  write_text(files / "empty.toml", "");
  write_text(files / "a_file", "not a directory\n");
  fs::remove(files / "missing.toml");
  fs::create_directories(kWork / "out");
}

class BadInput : public ::testing::TestWithParam<Case> {};

TEST_P(BadInput, ExitTwoOneLineNothingWritten) {
  prepare_work();
  const Case& c = GetParam();
  const std::string exe = program_exe(c.program);
  std::error_code ec;
  if (c.out_preexists) {
    if (!fs::exists(c.out)) write_text(c.out, "pre-existing file\n");
  } else {
    fs::remove_all(c.out, ec);
  }
  const auto before = c.out_preexists && fs::is_regular_file(c.out) ? read_text(c.out) : std::string();
  std::vector<std::string> args = c.args;
  for (std::string& a : args)
    if (a == "{OUT}") a = c.out.string();

  const Outcome r = run(exe, args, c.name);
  const std::vector<std::string> lines = non_empty_lines(r.err);
  std::printf("%s: exit %d (expected 2), %.3f s (bound %.0f s), %zu stderr line(s): %s\n", c.name.c_str(),
              r.exit_code, r.wall_s, kTimeBound, lines.size(), lines.empty() ? "" : lines[0].c_str());
  EXPECT_EQ(r.exit_code, 2) << "stderr: " << r.err;
  EXPECT_LT(r.wall_s, kTimeBound);
  ASSERT_EQ(lines.size(), 1u) << "stderr: " << r.err;
  EXPECT_EQ(lines[0].rfind(c.prefix + ": ", 0), 0u) << "the line does not start with '" << c.prefix << ": '";
  if (c.out_preexists) {
    if (fs::is_regular_file(c.out)) EXPECT_EQ(read_text(c.out), before) << c.out << " was changed";
    else EXPECT_TRUE(fs::is_directory(c.out) && fs::is_empty(c.out)) << c.out << " was written into";
  } else {
    EXPECT_FALSE(fs::exists(c.out)) << c.out << " was created";
  }
}

INSTANTIATE_TEST_SUITE_P(All, BadInput, ::testing::ValuesIn(make_cases()),
                         [](const ::testing::TestParamInfo<Case>& p) { return p.param.name; });

// --help is not an error: exit 0, the usage on stdout.
TEST(BadInputHelp, HelpExitsZero) {
  prepare_work();
  for (Program p : {Program::sph, Program::fem, Program::lem}) {
    const std::string exe = program_exe(p);
    if (exe.empty()) continue;
    const Outcome r = run(exe, {"--help"}, std::string(program_name(p)) + "_help");
    std::printf("%s --help: exit %d, %.3f s\n", program_name(p), r.exit_code, r.wall_s);
    EXPECT_EQ(r.exit_code, 0) << program_name(p);
  }
}

}  // namespace
