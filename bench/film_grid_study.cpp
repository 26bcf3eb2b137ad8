// Discretisation study of the ring-face oil film (ringgas/lubrication/reynolds_film.hpp): for
// every ring of a lubricated engine case, its face's film on the case's kind of grid (graded or
// uniform, the pack model's grading) at 8 ... 128 cells against the same grid at 1024 cells.
// Per ring and state (h_min = 1 and 3 sigma; U = +8 and -8 m/s; mu = 10 mPa s; 3 bar above the
// face, 1 bar below; dh_min/dt = 0) it prints the 1024-cell load W [N/m] and friction F [N/m]
// and, per cell count, their relative errors W/F (docs/lubrication.md "Cost", session 7: the
// taper's shrink smoothly; the oil ring's land's change sign and size from one count to the
// next below 32 cells, where its wedge and rupture fall among the cells near the edge radius's
// tangency: +22 % at 24 cells, +3 % at 32 on the shipped case; with the 2 sigma grading used
// before, -15 % at 32).
//   build/bin/film_grid_study cases/engine_5p4_v8_2000rpm_lubricated.toml
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "io/engine_case_file.hpp"
#include "ringgas/engine_case.hpp"
#include "ringgas/lubrication/film_grid.hpp"
#include "ringgas/lubrication/reynolds_film.hpp"
#include "ringgas/pack_model.hpp"
#include "studies/area_library.hpp"

namespace {

using namespace ringtwist;
using namespace ringtwist::ringgas::lube;

constexpr int kReferenceCells = 1024;
const std::vector<int> kCells = {8, 12, 16, 24, 32, 48, 64, 128};

FilmSolution solve(const FaceProfile& face, const RingFilmParameters& p, int cells, double h_min_m,
                   const FilmFlow& flow) {
  const double sigma = p.asperity.sigma_m;
  ReynoldsFilm film(face,
                    film_cell_faces(face, {.cells = cells,
                                           .reference_film_m = p.grid_reference_roughness * sigma,
                                           .uniform_share = p.grid_uniform_share}),
                    sigma);
  film.set_gap(h_min_m, 0.0);
  return film.solve_with_squeeze(flow, 0.0);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s ENGINE_CASE.toml (with [lubrication] enabled = true)\n",
                 argv[0]);
    return 2;
  }
  try {
    studies::AreaLibrary library;
    const ringgas::EngineCase e = io::load_engine_case(argv[1], library);
    if (!e.lubrication.enabled) {
      std::fprintf(stderr, "%s: [lubrication] enabled is false: no ring-face film to study\n",
                   argv[1]);
      return 2;
    }
    const ringgas::ChamberCycle chamber = ringgas::chamber_cycle(e);
    const ringgas::PackModel model(e, chamber.trace);
    std::printf(
        "# %s: %s grid, %s condition; relative errors against %d cells, W / F\n", argv[1],
        e.lubrication.graded_grid ? "graded" : "uniform",
        e.lubrication.condition == CavitationCondition::Reynolds ? "Reynolds" : "Half-Sommerfeld",
        kReferenceCells);
    for (std::size_t k = 0; k < model.rings().size(); ++k) {
      const ringgas::PackRing& pr = model.rings()[k];
      if (!pr.film) continue;
      const FaceProfile& face = pr.film->profile();
      const RingFilmParameters& p = pr.film->parameters();
      for (double lambda : {1.0, 3.0})
        for (double U : {8.0, -8.0}) {
          FilmFlow flow;
          flow.sliding_velocity_m_s = U;
          flow.viscosity_Pa_s = 0.01;
          flow.p_top_Pa = 3e5;
          flow.p_bottom_Pa = 1e5;
          flow.reference_split_z_m = face.contact_z_m;
          flow.condition = p.condition;
          const double h = lambda * p.asperity.sigma_m;
          const FilmSolution ref = solve(face, p, kReferenceCells, h, flow);
          std::printf("%-12s h=%.0f sigma U=%+.0f m/s: W=%.4g F=%.4g |", e.rings[k].name.c_str(),
                      lambda, U, ref.load_N_per_m, ref.friction_N_per_m());
          for (int n : kCells) {
            const FilmSolution s = solve(face, p, n, h, flow);
            const auto rel = [](double a, double b) {
              return std::abs(b) > 1e-6 ? a / b - 1.0 : a - b;  // an unloaded face: absolute
            };
            std::printf(" %d:%+.1e/%+.1e", n, rel(s.load_N_per_m, ref.load_N_per_m),
                        rel(s.friction_N_per_m(), ref.friction_N_per_m()));
          }
          std::printf("\n");
        }
    }
  } catch (const std::exception& ex) {
    std::fprintf(stderr, "film_grid_study: %s\n", ex.what());
    return 1;
  }
  return 0;
}
