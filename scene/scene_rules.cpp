#include "scene_rules.h"

namespace slope {

void check_strength_reduction_scene(const Scene& scene, Solver solver) {
  if (!scene.has_feature_point)
    throw SceneError(scene.file, "geometry.feature_point",
                     "missing (a factor of safety judges stability by the feature point's displacement)");
  if (scene.material.model != MaterialModel::drucker_prager)
    throw SceneError(scene.file, "material.model",
                     "must be \"drucker_prager\" for a factor of safety (an elastic slope never fails)");
  if (solver == Solver::sph && !(scene.sph.geostatic_time > 0))
    throw SceneError(scene.file, "sph.geostatic_time",
                     "must be > 0 for a factor of safety (every SRF run starts from the geostatic equilibrium)");
}

}  // namespace slope
