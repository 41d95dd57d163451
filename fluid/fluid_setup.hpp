#pragma once
/// What the fluid executable reads from a scene: the grid and its ranks, the fluid, the
/// boundaries, the pressure solver, the time step and the outputs. Every key checked.
#include <array>
#include <filesystem>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common/scene.hpp"
#include "coupler/lumen_outline.hpp"
#include "fluid/boundary_conditions.hpp"
#include "fluid/effects/wall.hpp"
#include "fluid/immersed_boundary.hpp"
#include "fluid/linear_solver.hpp"
#include "fluid/navier_stokes.hpp"

namespace urosim::fluid {

/// The velocity at t = 0: at rest, uniform, or the Taylor-Green vortex in the (x, y) plane
/// (validation.md; the box must be one period 2 pi / k in x and y).
struct InitialCondition {
  enum class Kind { kRest, kUniform, kTaylorGreen };
  Kind kind = Kind::kRest;
  std::array<double, 3> velocity{};  ///< kUniform
  double amplitude = 0;              ///< kTaylorGreen: U
};

struct Probe {
  std::string name;
  std::array<double, 3> at{};
};

/// A plane normal to one axis through which the flow rate is reported (the nearest face plane).
struct FlowPlane {
  std::string name;
  int normal = 0;
  double at = 0;
  /// `within: {centre, radius}`: only the faces whose centres lie in that disc of the plane
  /// (infinite radius: the whole plane).
  std::array<double, 3> centre{};
  double radius = std::numeric_limits<double>::infinity();
};

/// A reduced domain (thesis 4.3): the box in blocks of `size` cells, only `active` kept.
struct BlockSpec {
  std::array<int, 3> size{};
  std::vector<std::array<int, 3>> active;
  /// `around_walls`: the active blocks derived from the walls (reduced_domain.hpp), `margin`
  /// beyond every kernel's support.
  bool around_walls = false;
  double margin = 0;
};

struct FluidSetup {
  Grid grid;
  std::optional<BlockSpec> blocks;
  std::array<int, 3> dims{0, 0, 0};  ///< process grid (0: free)
  int ranks = 1;
  FluidProperties properties;
  std::unique_ptr<BoundaryConditions> boundaries;
  StepOptions step;  ///< the pressure solver and the viscous scheme
  InitialCondition initial;
  /// fluid.immersed_boundary, present when fluid.effects names a wall or the scene is coupled.
  std::optional<IbOptions> ib;
  /// The scene has a solid: block: the fluid is one side of the coupled run, its wall the
  /// solid's lumen.
  bool coupled = false;
  /// Coupled: the solid's lumen at t_0 (its end rings open on the faces' `region: lumen`).
  std::optional<coupler::LumenOutline> solid_lumen;
  double retraction = 0;    ///< the points' move into the wall, a share of the smallest h
  std::vector<Wall> walls;  ///< fluid.effects: rigid_wall, prescribed_wall

  std::optional<double> dt;  ///< time.fluid_dt; nullopt: auto
  double safety = 0.5;       ///< time.fluid_safety: the share of the smallest limit auto takes
  double end_time = 0;
  long max_steps = 0;  ///< time.max_steps (0: none)
  std::optional<double>
      steady;  ///< time.steady_tolerance: stop when max|du| / max|u| per step is below
  double velocity_bound = 1e4;  ///< cm/s; beyond it the run has blown up

  double fields_every = 0, series_every = 0;
  std::vector<Probe> probes;
  std::vector<FlowPlane> planes;
  double checkpoint_every = 0;  ///< s; 0: a checkpoint at the end only when restart is asked
  bool checkpoint = false;
  std::optional<std::filesystem::path> restart;
  std::vector<std::string> verifications;  ///< diagnostics the scene names
};

/// Asks the coupled run's solid for its lumen, once the grid and the forcing are read.
using SolidWallQuery = std::function<coupler::LumenOutline(const coupler::WallRequest&)>;

/// @param ranks  the size of the fluid's communicator (fluid.ranks must agree with it)
/// @throws InputError naming the key for anything out of range or unknown.
/// @param base_dir  the scene's folder, where its relative files are read from
/// @param solid_wall  coupled: the partner's lumen (empty: a coupled scene read for its keys
///   alone, whose `region: lumen` then finds no lumen)
FluidSetup read_fluid_setup(const Node& root, int ranks, const std::filesystem::path& base_dir = {},
                            const SolidWallQuery& solid_wall = {});

}  // namespace urosim::fluid
