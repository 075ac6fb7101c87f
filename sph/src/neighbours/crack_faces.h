// The faces of the pre-cracks: which particle pairs a pre-crack separates.
//
// Owns the crack centre lines of a scene and one predicate. A pre-crack is an open slot
// (scene.h, Crack); the particle generator leaves out the lattice points inside it. With
// sph.crack_faces = "cut" the slot is also a cut between its faces, the particles whose
// reference (initial) positions X lie within `reach` (the neighbour radius) of its centre
// line [a_k, b_k] (bounding box test):
//   pair (i, j) cut  <=>  X_i, X_j both near crack k  and  [X_i, X_j] intersects [a_k, b_k].
// (A pair whose members began farther apart than that, debris that has travelled, is not a
// pair of faces and interacts.)
// Without it a slot one particle wide (the paper's 4 cm crack at dx = 4 cm) leaves its two
// faces 2 dx apart, inside the kernel support 2h = 2.4 dx, and they still exchange stress
// through the kernel's tail: the crack is partly bridged, by an amount that changes with dx.
// The cut uses the reference positions, so a pre-crack stays open (its faces, once apart,
// never interact again), like a broken bond; near the crack tip pairs that pass below the
// tip interact as in the intact material, which puts the tip where the scene says at every
// resolution. Ghost particles (mirrors across free-slip walls) see no cut.
#pragma once

#include "scene.h"

#include <vector>

namespace sph {

class CrackFaces {
public:
  CrackFaces() = default;
  // The centre lines of the scene's pre-cracks; reach: the largest pair distance that will be
  // asked about (the neighbour radius), which bounds the particles that can be near a cut.
  CrackFaces(const std::vector<slope::Crack>& cracks, double reach);

  bool empty() const { return segments_.empty(); }
  // True when a pair with a member at X could cross a centre line: X within reach of one.
  bool near(double x, double y) const;
  // True when the segment [P, Q] crosses a crack's centre line (touching counts). Symmetric
  // bit for bit in (P, Q): the endpoints are ordered before the test.
  bool separates(double px, double py, double qx, double qy) const;

private:
  struct Segment {
    double ax, ay, bx, by;
    double xlo, xhi, ylo, yhi;  // bounding box grown by reach
  };
  std::vector<Segment> segments_;
};

}  // namespace sph
