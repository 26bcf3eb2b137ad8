#pragma once
// A network of gas volumes joined by orifices (seed Eq. 4-8).
//
// Volumes have a constant volume; each is isothermal (constant temperature, Eq. 8:
// dp/dt = R T / V (sum mdot_in - sum mdot_out)), or adiabatic (energy balance of an ideal gas:
// dp/dt = gamma R / V (sum mdot_in T_in - sum mdot_out T)). Boundary nodes (the chamber, the
// crankcase) have a pressure imposed from outside. Each path carries the orifice flow of Eq. 6-7
// through an area given at each evaluation.
//
// ODE state: per volume its mass m [kg] (and its pressure p [Pa] if adiabatic), then per path
// the cumulative masses that crossed it forward and backward [kg]. The rates conserve mass
// exactly: the volume masses plus the net boundary exchanges is a linear invariant, which the
// BDF/Newton integrator keeps to round-off.
#include <string>
#include <vector>

#include "ringgas/orifice_flow.hpp"

namespace ringtwist::ringgas {

class GasNetwork {
 public:
  explicit GasNetwork(GasProperties gas) : gas_(gas) {}

  int add_volume(std::string name, double volume_m3, double temperature_K, bool adiabatic = false);
  int add_boundary(std::string name, double temperature_K);
  /// A path from node a to node b (positive flow a -> b).
  int add_path(std::string name, int a, int b);

  [[nodiscard]] int node_count() const { return static_cast<int>(nodes_.size()); }
  [[nodiscard]] int path_count() const { return static_cast<int>(paths_.size()); }
  [[nodiscard]] int state_size() const { return cumulative_offset_ + 2 * path_count(); }
  [[nodiscard]] bool is_boundary(int node) const { return nodes_.at(node).boundary; }
  [[nodiscard]] const std::string& node_name(int node) const { return nodes_.at(node).name; }
  [[nodiscard]] const std::string& path_name(int path) const { return paths_.at(path).name; }
  [[nodiscard]] int path_from(int path) const { return paths_.at(path).a; }
  [[nodiscard]] int path_to(int path) const { return paths_.at(path).b; }
  [[nodiscard]] double volume_m3(int node) const { return nodes_.at(node).V; }
  [[nodiscard]] const GasProperties& gas() const { return gas_; }

  /// Writes the state of volume `node` at pressure p (mass from the ideal gas law).
  void set_volume_pressure(double* y, int node, double p_Pa) const;
  /// Zeroes the cumulative path masses.
  void reset_cumulative(double* y) const;
  /// Pressures [Pa] and temperatures [K] of every node; boundary pressures are given in node order
  /// (entries for volumes are ignored).
  void node_states(const double* y, const std::vector<double>& boundary_p, std::vector<double>& p,
                   std::vector<double>& T) const;
  /// Path mass flows [kg/s] for the given path areas [m^2], and the state derivatives.
  void rates(const double* y, const std::vector<double>& boundary_p,
             const std::vector<double>& area_m2, double* dydt, std::vector<double>& mdot) const;
  /// Cumulative forward / backward mass of a path in the state [kg].
  [[nodiscard]] double forward_mass(const double* y, int path) const {
    return y[cumulative_offset_ + 2 * path];
  }
  [[nodiscard]] double backward_mass(const double* y, int path) const {
    return y[cumulative_offset_ + 2 * path + 1];
  }
  /// Total gas mass in the volumes [kg].
  [[nodiscard]] double volume_mass(const double* y) const;
  /// A reference mass per volume (at 1 bar) for absolute tolerances.
  [[nodiscard]] std::vector<double> state_scale() const;

 private:
  struct Node {
    std::string name;
    double V = 0, T = 0;
    bool boundary = false, adiabatic = false;
    int offset = -1;  ///< state index of m (p follows if adiabatic)
  };
  struct Path {
    std::string name;
    int a = 0, b = 0;
  };
  GasProperties gas_;
  std::vector<Node> nodes_;
  std::vector<Path> paths_;
  int cumulative_offset_ = 0;
};

}  // namespace ringtwist::ringgas
