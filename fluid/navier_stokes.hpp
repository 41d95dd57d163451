#pragma once
/// The incompressible Navier-Stokes step on the staggered grid (thesis 2.2.3-2.2.7): finite
/// volume convection with face averages (Eqs 2.16-2.18), the viscous term as nu Lap_h u
/// (Eqs 2.24-2.28 less the d/dx_i (div u) part, which the projection makes zero), second-order
/// Adams-Bashforth with the projection of Eqs 2.37-2.41, a body force.
///
/// With r = dt_n / dt_(n-1) and beta = 1 + r / 2 (3/2 at a constant step, Eq 2.37; the first step
/// is forward Euler, r = 0):
///   u*      = u^n + dt [beta H^n - (r/2) H^(n-1) + (r/2) grad p^(n-1) / rho + f / rho]   (2.39)
///   Lap p^n = rho div u* / (beta dt)                                                     (2.40)
///   u^(n+1) = u* - beta dt grad p^n / rho                                                (2.41)
/// H = -div(u u) + nu Lap u. With the semi-implicit option the viscous term leaves H for
/// Crank-Nicolson, (1 - nu dt / 2 Lap_h) u* = u^n + dt [AB2 of -div(u u) + nu / 2 Lap_h u^n + ...],
/// three Helmholtz solves by hypre per step; it lifts the viscous limit (low-Reynolds scenes).
/// Its projection is the incremental pressure correction (van Kan 1986): the predictor takes
/// the whole old gradient, -dt grad p^(n-1) / rho, and the Poisson solve the increment phi,
/// u^(n+1) = u* - dt grad phi / rho, p^n = p^(n-1) + phi. Eq 2.39's form would leave its steady
/// state off by O(nu dt / h^2) at no-slip walls, where the implicit operator meets the pressure
/// gradient carried in u*; the incremental form's steady state is the discrete steady equations.
/// The step is split in predict() and project() so that the immersed
/// boundary's forcing loop (Eqs 2.53-2.58) can iterate force, u* and p between them.
#include <array>
#include <memory>
#include <vector>

#include "common/log.hpp"
#include "fluid/boundary_conditions.hpp"
#include "fluid/cell_field.hpp"
#include "fluid/ghost_exchange.hpp"
#include "fluid/grid.hpp"
#include "fluid/linear_solver.hpp"

namespace urosim::fluid {

struct FluidProperties {
  double density = 1.0;                ///< g/cm3
  double viscosity = 0.01;             ///< dynamic, P
  std::array<double, 3> body_force{};  ///< dyn/cm3, uniform (e.g. rho g)
  double nu() const { return viscosity / density; }
};

struct StepOptions {
  SolverMethod method = SolverMethod::kPfmgPcg;
  SolverOptions pressure;
  bool crank_nicolson = false;  ///< the viscous term semi-implicit
  SolverOptions viscous;        ///< its Helmholtz solves (the pressure's settings by default)
};

/// Everything a restart needs: u^n, the last pressure, H^(n-1) and the last step.
struct FlowState {
  std::array<PatchField, 3> u;       ///< cm/s on the faces
  PatchField p;                      ///< Ba at the cell centres: the last pressure solved
  std::array<PatchField, 3> h_prev;  ///< H^(n-1), cm/s2; unused while dt_prev == 0
  double time = 0;
  long step = 0;
  double dt_prev = 0;  ///< 0: no history yet (the next step is forward Euler)
};

/// The step limits of the current velocity (s): convective at Courant number 1 and the
/// explicit viscous one of AB2 (its real stability interval is [-1, 0], half of Euler's).
struct StepLimits {
  double convective = 0, viscous = 0;
  double smallest() const { return convective < viscous ? convective : viscous; }
};

/// What the end of a step looks at, from one pass over the faces and one over the cells.
struct FlowScan {
  double max_divergence = 0;  ///< as max_divergence()
  StepLimits limits;          ///< as limits()
  double max_speed = 0;       ///< max |u| over the faces (NaNs passed over)
  double sum_u2 = 0;          ///< sum of u^2 over the faces
  /// A velocity beyond the bound (or not finite while the bound is), or a pressure not finite.
  bool beyond_bound = false;
};

class NavierStokes {
 public:
  NavierStokes(const Grid& grid, const Decomposition& dec, const BoundaryConditions& bc,
               FluidProperties properties, StepOptions options, int ghosts = 1);

  FlowState& state() { return state_; }
  const FlowState& state() const { return state_; }
  const Grid& grid() const { return grid_; }
  const Decomposition& decomposition() const { return dec_; }
  const BoundaryConditions& boundaries() const { return bc_; }
  const FluidProperties& properties() const { return props_; }

  /// Fills the velocity's and pressure's ghosts and boundary values (after setting u or p).
  void apply_boundaries();
  /// Collective. Under Crank-Nicolson the viscous limit is infinite.
  StepLimits limits() const;
  bool crank_nicolson() const { return options_.crank_nicolson; }
  /// Wall time by part: predict (H, AB2, boundaries), viscous_solve (Crank-Nicolson),
  /// pressure_solve (hypre), correct (the rest of the projection).
  const Timers& timers() const { return timers_; }
  /// The last step's Helmholtz solves: iterations summed over the components, the largest
  /// residual (Crank-Nicolson).
  const SolveResult& last_viscous_solve() const { return last_viscous_; }

  /// u* from u^n (in place in state().u), for a step of dt.
  void predict(double dt);
  /// A force per unit mass on the faces (cm/s2, each component on its own faces), added to the
  /// body force in every predict() from now on; null: none. The immersed boundary's last force
  /// goes here, inside the Crank-Nicolson solve: added after it, its steady state would carry an
  /// error nu dt / 2 Lap f, of the order of nu dt / h^2 next to a wall.
  void set_forcing(const std::array<PatchField, 3>* f) { forcing_ = f; }
  /// A drag -k u per unit mass (k >= 0 in 1/s, each component on its own faces), implicit in
  /// every predict() from now on: u* /= 1 + dt k (Brinkman penalisation: Angot, Bruneau & Fabrie
  /// 1999; k dt >> 1 holds the fluid there at rest, whatever dt). null: none.
  void set_damping(const std::array<PatchField, 3>* k) { damping_ = k; }
  /// Solves p^n, corrects u* to u^(n+1), fills the boundaries and advances time and step.
  SolveResult project();
  /// project() in two: the pressure (or, under Crank-Nicolson, its increment) from div u as it
  /// stands, ghosts filled, u untouched; then u -= correction_factor() grad of it, the
  /// boundaries, time and step. The immersed boundary's loop solves several times between.
  /// max_iterations > 0: the solve stops after at most that many, converged or not.
  SolveResult solve_pressure(int max_iterations = 0);
  void correct();
  /// The field correct() takes the gradient of (p, or the increment phi) and its factor
  /// (beta dt / rho, or dt / rho), valid after predict().
  const PatchField& correcting_pressure() const;
  double correction_factor() const;
  SolveResult step(double dt) {
    predict(dt);
    return project();
  }

  /// max |div u| over the cells (1/s). Collective.
  double max_divergence() const;
  /// max_divergence(), limits() and the velocity's extremes in two passes and two reductions,
  /// where each alone makes its own. Collective.
  FlowScan scan(double velocity_bound) const;
  /// div u of cell (i, j, k) of local patch q (ghosts filled).
  double divergence(std::size_t q, int i, int j, int k) const;
  /// The exchange plans of the cell-centred fields and the faces of direction d.
  const GhostExchange& cell_exchange() const { return exchange_cell_; }

 private:
  void compute_h(int c, std::size_t patch, int k, double* out, CellField* half_viscous) const;
  void advance_plane(int c, std::size_t q, int k, const double* hn, double r);
  void fill_velocity();
  void fill_pressure(PatchField& p, bool increment);
  void viscous_solve(int c, double dt);
  StepLimits limits_of(double rate) const;
  Grid grid_;
  const Decomposition& dec_;
  const BoundaryConditions& bc_;
  FluidProperties props_;
  GhostExchange exchange_cell_;
  std::array<GhostExchange, 3> exchange_face_;
  FlowState state_;
  std::array<std::array<std::vector<double>, 2>, 3> plane_h_;  // H^n on two planes a component
  PatchField rhs_;
  StepOptions options_;
  std::unique_ptr<LinearSolver> poisson_;
  // Crank-Nicolson only: the pressure increment, the Helmholtz right-hand sides and solvers, set up
  // for one dt.
  PatchField increment_;
  PatchField increment_prev_;  // phi^(n-1), for the start of the next solve
  int increments_ = 0;         // phi solved in a row at this dt
  std::array<PatchField, 3> helmholtz_rhs_;
  std::array<std::unique_ptr<LinearSolver>, 3> helmholtz_;
  double helmholtz_dt_ = 0;
  SolveResult last_viscous_;
  Timers timers_;
  double dt_ = 0, beta_ = 1;
  double boundary_rate_ = 0;
  const std::array<PatchField, 3>* damping_ = nullptr;
  const std::array<PatchField, 3>* forcing_ =
      nullptr;  // the largest |v_d| / h_d of a wall or an inflow, 1/s
};

}  // namespace urosim::fluid
