// Failure-path extraction: shear bands from accumulated plastic strain, and the times of the
// events of a slope collapse.
//
// A band is a connected set of real particles whose accumulated equivalent plastic strain is
// at least a threshold, connectivity taken on the initial lattice (8-neighbourhood of the
// reference positions), so that a band stays one band however far its parts have moved.
// The events (first time each happens, checked at a fixed interval of simulated time):
//   band_links_crack_tip_and_toe   one band touches the buried tip of crack 1 and the toe
//   crack_I_links_crack_J          one band touches crack I and crack J (adjacent cracks)
//   crack_N_reaches_top_surface    one band touches the uppermost crack and the top surface
//   band_links_toe_and_top         one band runs from the toe to the top surface or a crack open to it
//   block_separates                after the band is through, the feature point (crest) has moved
//                                  by more than 2 dx: the sliding block has parted from the slope
//   motion_stops                   after separation, the kinetic energy of the real particles falls
//                                  below 1 % of its peak (a few stray particles may still move)
// "Touches" means a member lies within 1.5 dx (reference positions) of the feature.
#pragma once

#include "particles.h"
#include "scene.h"

#include <nlohmann/json.hpp>

#include <map>
#include <string>
#include <vector>

namespace sph {

struct Band {
  std::vector<size_t> members;                    // particle indices
  std::vector<std::array<double, 2>> centreline;          // current positions, along the band
  std::vector<std::array<double, 2>> initial_centreline;  // the same on the initial positions
  std::vector<std::string> touches;               // features it touches
};

class FailureTracker {
public:
  FailureTracker(const slope::Scene& scene, double dx, double eps_threshold = 0.01);

  // Bands of the current state, largest first.
  std::vector<Band> bands(const Particles& p) const;
  // Records the events reached at time t; `feature` is the feature particle's index.
  void check(const Particles& p, double t, size_t feature, double kinetic_energy);

  const std::map<std::string, double>& events() const { return events_; }
  double peak_energy() const { return peak_energy_; }
  // The events and peak kinetic energy so far, from a checkpoint (checkpoint.h).
  void restore(const std::map<std::string, double>& events, double peak_energy) {
    events_ = events;
    peak_energy_ = peak_energy;
  }
  // Events, thresholds and the largest band's centreline, for summary.json.
  nlohmann::json report(const Particles& p) const;

private:
  struct Feature {
    std::string name;
    std::array<double, 2> a, b;  // a segment (a point when a == b)
  };
  bool touches(const Particles& p, const std::vector<size_t>& members, const Feature& f) const;

  const slope::Scene& scene_;
  double dx_, eps_;
  double peak_energy_ = 0.0;
  double xmin_, ymin_, ymax_;
  int ni_, nj_;
  std::vector<Feature> features_;
  std::map<std::string, double> events_;
};

}  // namespace sph
