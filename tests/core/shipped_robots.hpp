// What the core tests of the shipped URDF robots share: a document of
// presets/robots/urdf/ as text, and random joint vectors.
#pragma once

#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include "flextune/types.hpp"

namespace flextune::test {

/// presets/robots/urdf/`name`, as text.
inline std::string shipped_urdf(const std::string& name) {
  std::ifstream in(std::string(FLEXTUNE_PRESET_DIR) + "/robots/urdf/" + name);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

/// n entries drawn uniformly from [-scale, scale].
inline JointVector random_vector(std::mt19937& rng, int n, double scale) {
  std::uniform_real_distribution<double> u(-scale, scale);
  JointVector v(n);
  for (int i = 0; i < n; ++i) v(i) = u(rng);
  return v;
}

}  // namespace flextune::test
