#pragma once
/// The solid's part of the scene, read and checked once: mesh, material, time, solve mode, output.
#include <filesystem>
#include <optional>
#include <string>

#include "common/scene.hpp"
#include "solid/materials/wall_material.hpp"
#include "solid/mesh.hpp"
#include "solid/mesh_ureter.hpp"
#include "solid/solid_solver.hpp"

namespace urosim::solid {

struct SolidSetup {
  TetMesh mesh;
  std::string mesh_source;  ///< "generated tube", "generated ureter" or the file
  std::string mesh_kind;    ///< tube | ureter (generated) | file
  /// generate: ureter: what was built (section, centre line, segment, counts); else nullopt.
  std::optional<UreterMeshSpec> ureter;
  /// solid.ib_points.h (cm), the fluid cell size the lumen's immersed-boundary points are made
  /// for (errata: IB point spacing); nullopt: no IB points.
  std::optional<double> ib_points_h;
  MeshQuality quality;
  WallMaterial material;
  std::string material_model;  ///< linear | equivalent_strain_table | equivalent_strain_potential
  int threads = 1;

  bool quasi_static = false;
  RelaxationOptions relaxation;
  double mass_damping = 0;  ///< dynamic runs: a fixed mass-proportional coefficient (1/s)
  /// solve.mass_scaling.dt: every element's limit raised to it by its density (dynamic runs).
  std::optional<double> mass_scaling_dt;
  /// solve.mass_scaling.modulus: the Young's modulus (Ba) the scaled limits hold at; default the
  /// wall's initial one.
  std::optional<double> mass_scaling_modulus;

  std::optional<double> dt;  ///< nullopt: auto
  double safety = 0.9;       ///< auto dt = safety x stable limit
  double end_time = 0;       ///< s; quasi-static: an upper bound only (0 = none)

  double fields_every = 0;  ///< s; 0: first and last state only
  double series_every = 0;  ///< s; 0: every 100 steps
};

/// Reads time:, output: (fields_every, series_every) and solid: except solid.effects, which the
/// effects read themselves. Relative file names are taken from the scene file's folder.
/// @throws InputError naming the key.
SolidSetup read_solid_setup(const Scene& scene, const Node& root);

}  // namespace urosim::solid
