// The HDF5 checkpoint (sph/src/io/checkpoint.h): what is written comes back bit for bit, and a
// damaged or foreign file is refused with its path named.
#include "checkpoint.h"
#include "scene.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>

namespace {

std::string temp_path(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("slope_sph_test_checkpoint_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

sph::Checkpoint moving_slope_checkpoint() {
  const slope::Scene scene = slope::read_scene(std::string(SLOPE_SCENES) + "/slope_one_crack.toml",
                                               {"sph.dx = 0.16", "strength_reduction.srf = 4.0"});
  sph::SphSolver solver(scene);
  solver.setup();
  solver.set_strength_reduction(4.0);
  for (int i = 0; i < 200; ++i) solver.step();
  sph::Checkpoint c;
  c.state = solver.save_state();
  c.scene_name = scene.name;
  c.dx = scene.sph.dx;
  c.stage = 1;
  c.next_output = 0.25;
  c.next_check = std::numeric_limits<double>::infinity();
  c.dt_min = 1.0e-5;
  c.dt_max = 2.0e-5;
  c.particle_steps = 123456789012345;
  c.wall_before_s = 3.5;
  c.has_tracker = true;
  c.peak_energy = 42.0;
  c.events = {{"crack 1 links crack 2", 0.51}, {"block separates", 0.77}};
  c.snapshot_times = {0.0, 0.1, 0.2};
  c.snapshot_counts = {100, 100, 100};
  c.snapshot_dummy_counts = {50, 50, 50};
  c.field_names = {"x", "y", "sigma_xx"};
  return c;
}

}  // namespace

TEST(Checkpoint, RoundTripIsBitwise) {
  const sph::Checkpoint c = moving_slope_checkpoint();
  const std::string path = temp_path("roundtrip.h5");
  sph::write_checkpoint(path, c);
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
  sph::Checkpoint r = sph::read_checkpoint(path);

  EXPECT_EQ(r.scene_name, c.scene_name);
  EXPECT_EQ(r.dx, c.dx);
  EXPECT_EQ(r.stage, c.stage);
  EXPECT_EQ(r.next_output, c.next_output);
  EXPECT_TRUE(std::isinf(r.next_check));
  EXPECT_EQ(r.dt_min, c.dt_min);
  EXPECT_EQ(r.dt_max, c.dt_max);
  EXPECT_EQ(r.particle_steps, c.particle_steps);
  EXPECT_EQ(r.wall_before_s, c.wall_before_s);
  EXPECT_EQ(r.has_tracker, c.has_tracker);
  EXPECT_EQ(r.peak_energy, c.peak_energy);
  EXPECT_EQ(r.events, c.events);
  EXPECT_EQ(r.snapshot_times, c.snapshot_times);
  EXPECT_EQ(r.snapshot_counts, c.snapshot_counts);
  EXPECT_EQ(r.snapshot_dummy_counts, c.snapshot_dummy_counts);
  EXPECT_EQ(r.field_names, c.field_names);

  EXPECT_EQ(r.state.time, c.state.time);
  EXPECT_EQ(r.state.steps, c.state.steps);
  EXPECT_EQ(r.state.last.dt, c.state.last.dt);
  EXPECT_EQ(r.state.last.vmax, c.state.last.vmax);
  sph::Particles& a = const_cast<sph::Particles&>(c.state.particles);
  sph::Particles& b = r.state.particles;
  ASSERT_EQ(a.size(), b.size());
  ASSERT_GT(a.size(), 100u);
  int fields = 0;
  a.for_each_double_field([&](const char*, const auto&) { ++fields; });
  auto compare_all = [&](auto visit_a, auto visit_b) {
    std::vector<std::vector<char>> bytes_a, bytes_b;
    auto grab = [](std::vector<std::vector<char>>& out) {
      return [&out](const char*, const auto& v) {
        const char* p = reinterpret_cast<const char*>(v.data());
        out.emplace_back(p, p + v.size() * sizeof(v[0]));
      };
    };
    visit_a(grab(bytes_a));
    visit_b(grab(bytes_b));
    return bytes_a == bytes_b && !bytes_a.empty();
  };
  EXPECT_TRUE(compare_all([&](auto f) { a.for_each_double_field(f); }, [&](auto f) { b.for_each_double_field(f); }));
  EXPECT_TRUE(compare_all([&](auto f) { a.for_each_integer_field(f); }, [&](auto f) { b.for_each_integer_field(f); }));
  EXPECT_GT(fields, 10);
}

TEST(Checkpoint, DamagedOrForeignFilesAreRefusedByPath) {
  const sph::Checkpoint c = moving_slope_checkpoint();
  const std::string good = temp_path("good.h5");
  sph::write_checkpoint(good, c);

  // Truncated to half its length.
  const std::string cut = temp_path("truncated.h5");
  {
    std::ifstream in(good, std::ios::binary);
    std::vector<char> bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    std::ofstream out(cut, std::ios::binary);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size() / 2));
  }
  // Not HDF5 at all.
  const std::string text = temp_path("text.h5");
  std::ofstream(text) << "not a checkpoint\n";

  for (const std::string& path : {cut, text, temp_path("missing.h5")}) {
    try {
      (void)sph::read_checkpoint(path);
      ADD_FAILURE() << path << " was accepted";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    }
  }
}
