// Rules a scene must meet for a command, beyond the scene file's own validity (read_scene).
//
// This module owns the checks that depend on what is asked of a scene, so that every program
// applies the same rule to the same request and names the same key:
//  - a factor of safety by strength reduction (slope-sph fos, slope-fem fos) judges stability at
//    geometry.feature_point, which must be given, and reduces the strength of a
//    Drucker-Prager material (material.model = "drucker_prager": an elastic slope never fails);
//  - SPH's factor of safety restarts every SRF run from the geostatic equilibrium, so
//    sph.geostatic_time must be > 0 (slope-sph fos only; the FEM reference loads gravity in
//    its own load steps).
// Each check throws SceneError (FILE: KEY: message).
#pragma once

#include "scene.h"

namespace slope {

enum class Solver { sph, fem };

// Checks that `scene` can be judged by strength reduction with `solver`.
void check_strength_reduction_scene(const Scene& scene, Solver solver);

// Output paths, checked after the input was accepted and before anything is computed. Errors
// are SceneError(PATH, "--out", message), reported like a bad scene (exit 2).
// Creates the output directory `dir` (with its parents) after checking that it, or its nearest
// existing parent, is a writable directory: nothing is created when it cannot be.
void prepare_output_directory(const std::string& dir);
// Checks that the file `path` can be written (its folder exists and is writable, and `path` is
// not a directory) without creating it.
void check_output_file(const std::string& path);

}  // namespace slope
