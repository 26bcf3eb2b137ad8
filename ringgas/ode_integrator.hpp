#pragma once
// A stiff ODE integrator with event location: SUNDIALS CVODE (variable-order BDF, Newton with a
// dense finite-difference Jacobian) and its root finding, wrapped for a hybrid system whose
// discrete state may change at a root (an impact, a lift-off): the system's on_roots() then
// edits the state and the integrator restarts from there.
#include <memory>
#include <stdexcept>
#include <vector>

namespace ringtwist::ringgas {

class OdeSystem {
 public:
  virtual ~OdeSystem() = default;
  [[nodiscard]] virtual int size() const = 0;
  /// dy/dt at (t, y). Return false for a recoverable failure (CVODE retries with a smaller
  /// step). An exception stops the integration and leaves advance_to() unchanged (it is caught
  /// inside CVODE's C callback and re-thrown after CVODE returns).
  virtual bool rhs(double t, const double* y, double* dydt) = 0;
  [[nodiscard]] virtual int root_count() const { return 0; }
  /// Root functions g_k(t, y); a sign change of g_k is an event. May throw, as rhs().
  virtual void roots(double /*t*/, const double* /*y*/, double* /*g*/) {}
  /// Called at an event with the state at the root (editable) and which roots fired (+1 rising,
  /// -1 falling, 0 none). Returns true if the state or the discrete mode changed.
  virtual bool on_roots(double /*t*/, std::vector<double>& /*y*/,
                        const std::vector<int>& /*fired*/) {
    return false;
  }
  /// Called after every completed step with the state at its end (t, y): a system that carries
  /// state of its own beside the integrator's (the oil films' staggered integration,
  /// pack_model.hpp) advances it here. Called from the root functions' evaluation at the
  /// step's end (so only for a system with root_count() > 0), before roots() there; a root
  /// found inside the step then restarts the integration from it (on_restart()).
  virtual void after_step(double /*t*/, const double* /*y*/) {}
  /// Called when the integrator starts or restarts from (t, y) (the start, reset()).
  virtual void on_restart(double /*t*/, const double* /*y*/) {}
  /// Components that no right-hand side depends on (running integrals such as cumulative
  /// flows): the finite-difference Jacobian skips their (zero) columns.
  [[nodiscard]] virtual std::vector<int> quadrature_components() const { return {}; }
};

struct OdeOptions {
  double relative_tolerance = 1e-6;
  std::vector<double> absolute_tolerance;  ///< one per component
  double max_step = 0.0;                   ///< 0: unlimited
  long max_steps_per_call = 200000;
  /// Newton convergence coefficient (CVODE's default 0.1). Smaller values keep linear
  /// invariants such as total mass closer to round-off.
  double nonlinear_convergence = 0.0;
};

struct OdeStats {
  long steps = 0, rhs_evaluations = 0, events = 0, restarts = 0;
};

class OdeError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class OdeIntegrator {
 public:
  OdeIntegrator(OdeSystem& system, const OdeOptions& options, double t0,
                const std::vector<double>& y0);
  ~OdeIntegrator();
  OdeIntegrator(const OdeIntegrator&) = delete;
  OdeIntegrator& operator=(const OdeIntegrator&) = delete;

  /// Integrates to t_out (handling every event on the way); returns y(t_out), interpolated
  /// inside a step unless t_out is the stop time.
  const std::vector<double>& advance_to(double t_out);
  /// Steps never pass this time (the end of a cycle, where the state is then edited).
  void set_stop_time(double t_stop);
  /// Replaces the state at the current time (e.g. at the start of a new cycle).
  void reset(double t, const std::vector<double>& y);
  [[nodiscard]] double time() const { return t_; }
  [[nodiscard]] const std::vector<double>& state() const { return y_; }
  [[nodiscard]] OdeStats stats() const;

  struct Impl;  ///< CVODE handles (public only for the C callbacks in the .cpp)

 private:
  std::unique_ptr<Impl> impl_;
  double t_ = 0.0;
  double t_stop_ = -1.0;
  std::vector<double> y_;
};

}  // namespace ringtwist::ringgas
