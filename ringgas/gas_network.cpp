#include "ringgas/gas_network.hpp"

#include <stdexcept>

namespace ringtwist::ringgas {

int GasNetwork::add_volume(std::string name, double V, double T, bool adiabatic) {
  if (!(V > 0.0)) throw std::invalid_argument("volume " + name + ": must be > 0 m^3");
  if (!(T > 0.0)) throw std::invalid_argument("volume " + name + ": temperature must be > 0 K");
  if (!paths_.empty()) throw std::logic_error("add all volumes before the paths");
  Node n{std::move(name), V, T, false, adiabatic, cumulative_offset_};
  cumulative_offset_ += adiabatic ? 2 : 1;
  nodes_.push_back(std::move(n));
  return node_count() - 1;
}

int GasNetwork::add_boundary(std::string name, double T) {
  if (!(T > 0.0)) throw std::invalid_argument("boundary " + name + ": temperature must be > 0 K");
  nodes_.push_back(Node{std::move(name), 0.0, T, true, false, -1});
  return node_count() - 1;
}

int GasNetwork::add_path(std::string name, int a, int b) {
  if (a < 0 || b < 0 || a >= node_count() || b >= node_count() || a == b)
    throw std::invalid_argument("path " + name + ": bad node indices");
  paths_.push_back(Path{std::move(name), a, b});
  return path_count() - 1;
}

void GasNetwork::set_volume_pressure(double* y, int node, double p) const {
  const Node& n = nodes_.at(node);
  if (n.boundary) return;
  y[n.offset] = p * n.V / (gas_.gas_constant_J_per_kgK * n.T);
  if (n.adiabatic) y[n.offset + 1] = p;
}

void GasNetwork::reset_cumulative(double* y) const {
  for (int k = cumulative_offset_; k < state_size(); ++k) y[k] = 0.0;
}

void GasNetwork::node_states(const double* y, const std::vector<double>& bp, std::vector<double>& p,
                             std::vector<double>& T) const {
  p.resize(nodes_.size());
  T.resize(nodes_.size());
  const double R = gas_.gas_constant_J_per_kgK;
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    const Node& n = nodes_[i];
    if (n.boundary) {
      p[i] = bp[i];
      T[i] = n.T;
    } else if (n.adiabatic) {
      p[i] = y[n.offset + 1];
      T[i] = p[i] * n.V / (y[n.offset] * R);
    } else {
      p[i] = y[n.offset] * R * n.T / n.V;
      T[i] = n.T;
    }
  }
}

void GasNetwork::rates(const double* y, const std::vector<double>& bp,
                       const std::vector<double>& area, double* dydt,
                       std::vector<double>& mdot) const {
  std::vector<double> p, T;
  node_states(y, bp, p, T);
  for (int k = 0; k < state_size(); ++k) dydt[k] = 0.0;
  mdot.assign(paths_.size(), 0.0);
  const double R = gas_.gas_constant_J_per_kgK, gm = gas_.gamma;
  for (std::size_t j = 0; j < paths_.size(); ++j) {
    const Path& q = paths_[j];
    const double m = orifice_mass_flow(p[q.a], T[q.a], p[q.b], T[q.b], area[j], gas_);
    mdot[j] = m;
    const double T_up = m >= 0 ? T[q.a] : T[q.b];
    for (int side = 0; side < 2; ++side) {
      const Node& n = nodes_[side == 0 ? q.a : q.b];
      if (n.boundary) continue;
      const double in = side == 0 ? -m : m;  // mass entering this node
      dydt[n.offset] += in;
      if (n.adiabatic) {
        // Inflow brings upstream enthalpy; outflow leaves at the node's own temperature.
        const double Tn = T[side == 0 ? q.a : q.b];
        dydt[n.offset + 1] += gm * R / n.V * (in > 0 ? in * T_up : in * Tn);
      }
    }
    dydt[cumulative_offset_ + 2 * j] = m > 0 ? m : 0.0;
    dydt[cumulative_offset_ + 2 * j + 1] = m < 0 ? -m : 0.0;
  }
}

double GasNetwork::volume_mass(const double* y) const {
  double m = 0.0;
  for (const Node& n : nodes_)
    if (!n.boundary) m += y[n.offset];
  return m;
}

std::vector<double> GasNetwork::state_scale() const {
  std::vector<double> s(static_cast<std::size_t>(state_size()), 0.0);
  double m_total = 0.0;
  for (const Node& n : nodes_) {
    if (n.boundary) continue;
    const double m = 1e5 * n.V / (gas_.gas_constant_J_per_kgK * n.T);
    s[n.offset] = m;
    if (n.adiabatic) s[n.offset + 1] = 1e5;
    m_total += m;
  }
  for (int k = cumulative_offset_; k < state_size(); ++k) s[k] = m_total;
  return s;
}

}  // namespace ringtwist::ringgas
