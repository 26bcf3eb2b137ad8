#include "viz/cycle_charts.hpp"

#include <algorithm>
#include <functional>
#include <stdexcept>

namespace ringtwist::viz {

namespace {
struct Series {
  std::string name;
  std::function<double(const ringgas::CycleRow&)> value;
};

Curve curve_of(const ringgas::CycleResult& r, const Series& s) {
  Curve cu;
  cu.name = s.name;
  for (const ringgas::CycleRow& row : r.rows) {
    cu.x.push_back(row.crank_angle_deg);
    cu.y.push_back(s.value(row));
  }
  return cu;
}

LineChart base(const CyclePlotOptions& o, const std::string& title) {
  LineChart c;
  c.title = o.title.empty() ? title : o.title + ": " + title;
  c.x_title = "crank angle [deg] (0: TDC of intake, 360: firing TDC)";
  c.x_min = 0.0;
  c.x_max = 720.0;
  c.x_tick_step = 90.0;
  c.x_marks = dead_centre_marks();
  return c;
}

LineChart chart(const ringgas::CycleResult& r, const std::vector<Series>& series,
                const std::string& title, const std::string& y_title, bool log_y,
                const CyclePlotOptions& o) {
  LineChart c = base(o, title);
  c.y_title = y_title;
  c.log_y = log_y;
  for (const Series& s : series) c.curves.push_back(curve_of(r, s));
  return c;
}

// The paths grouped as drawn: the chamber - top land exchange, then each ring's paths (named
// "<ring> upper flank", "<ring> lower flank", "<ring> end gap", "<ring> face (collapse)").
struct PathGroup {
  std::string title;
  std::vector<std::size_t> paths;
  std::vector<std::string> names;  ///< legend entries, the ring's name dropped
};
std::vector<PathGroup> path_groups(const ringgas::CycleResult& r) {
  static const char* kSuffixes[] = {" upper flank", " lower flank", " end gap",
                                    " face (collapse)"};
  std::vector<PathGroup> g;
  for (std::size_t k = 0; k < r.paths.size(); ++k) {
    const std::string& name = r.paths[k].name;
    std::string title = name, entry = name;
    for (const char* s : kSuffixes) {
      const std::string suf(s);
      if (name.size() > suf.size() && name.compare(name.size() - suf.size(), suf.size(), suf) == 0) {
        title = name.substr(0, name.size() - suf.size());
        entry = suf.substr(1);
        break;
      }
    }
    auto it = std::find_if(g.begin(), g.end(), [&](const PathGroup& p) { return p.title == title; });
    if (it == g.end()) {
      g.push_back({title, {}, {}});
      it = g.end() - 1;
    }
    it->paths.push_back(k);
    it->names.push_back(entry);
  }
  return g;
}

// One panel per path group; value(k, row index) of path k.
LineChart grouped(const ringgas::CycleResult& r, const std::string& title,
                  const std::string& y_title, const CyclePlotOptions& o,
                  const std::function<std::vector<double>(std::size_t)>& values) {
  LineChart c = base(o, title);
  std::vector<double> x;
  for (const ringgas::CycleRow& row : r.rows) x.push_back(row.crank_angle_deg);
  bool first = true;
  for (const PathGroup& g : path_groups(r)) {
    ChartPanel p;
    p.title = g.title;
    p.y_title = y_title;
    for (std::size_t i = 0; i < g.paths.size(); ++i) p.curves.push_back({g.names[i], x, values(g.paths[i]), false});
    if (first) {
      c.panel_title = p.title;
      c.y_title = p.y_title;
      c.curves = std::move(p.curves);
      first = false;
    } else {
      c.more_panels.push_back(std::move(p));
    }
  }
  return c;
}
}  // namespace

std::vector<XMark> dead_centre_marks() {
  return {{0.0, "TDC"}, {180.0, "BDC"}, {360.0, "firing TDC"}, {540.0, "BDC"}, {720.0, "TDC"}};
}

// Volumes in pack order (ringgas/pack_model.cpp): top land, behind the top ring, the land below
// it, behind the second ring, ...; the first two follow the chamber's tens of bar.
LineChart pressure_chart(const ringgas::CycleResult& r, const CyclePlotOptions& o) {
  LineChart c = base(o, "pressures");
  c.panel_title = "chamber, top land and behind the top ring";
  c.y_title = "pressure [bar]";
  c.log_y = o.log_pressure;
  c.curves.push_back(curve_of(
      r, {"chamber", [](const ringgas::CycleRow& row) { return row.chamber_pressure_Pa / 1e5; }}));
  ChartPanel lands{"the inter-ring lands and the grooves below the top ring", "pressure [bar]",
                   o.log_pressure, {}};
  for (std::size_t k = 0; k < r.volume_names.size(); ++k) {
    const Series s{r.volume_names[k],
                   [k](const ringgas::CycleRow& row) { return row.volume_pressure_Pa[k] / 1e5; }};
    (k < 2 ? c.curves : lands.curves).push_back(curve_of(r, s));
  }
  // The top land and the groove behind the top ring follow the chamber within a line's width
  // for most of the cycle: drawn nested (wide, narrower on top) so that all three show.
  for (std::size_t k = 0; k < c.curves.size(); ++k)
    c.curves[k].width_px = 2.0 + 2.5 * static_cast<double>(c.curves.size() - 1 - k);
  if (!lands.curves.empty()) c.more_panels.push_back(std::move(lands));
  return c;
}

LineChart flow_chart(const ringgas::CycleResult& r, const CyclePlotOptions& o) {
  return grouped(r, "mass flow rates (positive: toward the crankcase)", "mass flow [g/s]", o,
                 [&r](std::size_t k) {
                   std::vector<double> y;
                   for (const ringgas::CycleRow& row : r.rows)
                     y.push_back(row.path_mass_flow_kg_s[k] * 1e3);
                   return y;
                 });
}

LineChart cumulative_flow_chart(const ringgas::CycleResult& r, double speed_rpm,
                                const CyclePlotOptions& o) {
  if (!(speed_rpm > 0.0))
    throw std::invalid_argument("cumulative flow plot: the engine speed must be > 0 rpm");
  const double s_per_deg = 1.0 / (6.0 * speed_rpm);
  return grouped(r, "mass through each path since the cycle's start (positive: toward the crankcase)",
                 "mass [mg]", o, [&](std::size_t k) {
                   std::vector<double> y;
                   double m = 0.0;
                   for (std::size_t i = 0; i < r.rows.size(); ++i) {
                     if (i > 0) {
                       const double dt =
                           (r.rows[i].crank_angle_deg - r.rows[i - 1].crank_angle_deg) * s_per_deg;
                       m += 0.5 * dt *
                            (r.rows[i].path_mass_flow_kg_s[k] + r.rows[i - 1].path_mass_flow_kg_s[k]);
                     }
                     y.push_back(m * 1e6);
                   }
                   return y;
                 });
}

LineChart ring_chart(const ringgas::CycleResult& r, const std::vector<std::string>& names,
                     const std::string& title, const std::string& y_title, bool log_y,
                     const CyclePlotOptions& o, double (*value)(const ringgas::RingState&)) {
  std::vector<Series> s;
  for (std::size_t k = 0; k < names.size(); ++k)
    s.push_back({names[k], [k, value](const ringgas::CycleRow& row) { return value(row.rings[k]); }});
  return chart(r, s, title, y_title, log_y, o);
}

}  // namespace ringtwist::viz
