#pragma once
// The solid unit tests' linear wall: E = 5 kPa, nu 0.35, rho 1 g/cm3 (the thesis's linear wall,
// Table 6.1), with the given material damping (P).
#include "solid/materials/wall_material.hpp"

namespace urosim::solid {

inline WallMaterial linear_wall(double damping) {
  WallMaterial w;
  w.poisson = 0.35;
  w.shear_modulus = 50000.0 / (2 * 1.35);
  w.density = 1.0;
  w.damping = damping;
  return w;
}

}  // namespace urosim::solid
