#pragma once
// Cells of the Reynolds film on a face (reynolds_film.hpp): uniform, or graded toward where the
// face's gap changes by a large factor over a short length.
//
// Why: a film's pressure varies on the length scale L = h / |dh/dz| of its gap. A uniform grid
// resolves that on a barrel (the gap doubles over ~sqrt(2 R h), hundreds of um) but not on a
// flat land with rounded edges (the oil ring's rails: a 0.8 mm land, edge radius 0.1 mm, film
// ~ sigma = 0.36 um): there the converging wedge that carries the load is the last
// sqrt(2 rho h) ~ 10-30 um of the edge radius before its tangency with the land, one cell of a
// uniform 24-cell grid (33 um), and the land's friction fell by 0.7x per doubling of the cells.
//
// The graded grid equidistributes the density
//   rho(z) = beta / W + (1 - beta) [|r'| / (r + h_ref) + sqrt(|r''| / (r + h_ref))] / F,
// F the integral of the bracket over the face, r the face's recess (face_profile.hpp), W its
// width, h_ref a reference film (the smaller, the more the cells crowd where the gap is least
// and bends: the cycle takes a tenth of the roughness, docs/lubrication.md "Cells") and beta
// the share of cells spread evenly (the flat parts). The bracket is 1 / L of the
// untwisted face's gap h_ref + r, L the length over which it changes by a factor e: the first
// term where the face converges (on a monotone stretch its cells are uniform in ln(r + h_ref),
// each spanning the same factor of gap), the second where it bends (the barrel's apex, an edge
// radius's tangency with the land, where r' = 0 but the gap doubles within sqrt(2 rho h_ref)).
// On the piecewise-linear profile table the first term's integral is exact per segment
// (|ln((r1 + h)/(r0 + h))|), the second takes r'' as the slope change at each knot spread over
// its half segments; the faces of the N cells are where the cumulative integral reaches k / N.
// A flat pad (no recess variation) gets the uniform grid. The grid is smooth where the profile
// is (neighbouring cells differ by a factor 1 + O(1/N)), so the finite volumes keep their
// second order (tests).
#include <vector>

#include "ringgas/lubrication/face_profile.hpp"

namespace ringtwist::ringgas::lube {

struct FilmGridOptions {
  int cells = 24;
  /// h_ref of the density above [m]; <= 0: the uniform grid.
  double reference_film_m = 0.0;
  /// beta: share of the cells spread uniformly, in (0, 1].
  double uniform_share = 0.5;
};

/// The N + 1 cell faces, bottom_z_m() to top_z_m() of the face, increasing. Throws
/// std::invalid_argument for an invalid profile, fewer than 4 cells, a non-finite reference
/// film or a uniform share outside (0, 1].
std::vector<double> film_cell_faces(const FaceProfile& face, const FilmGridOptions& o);

/// N equal cells.
std::vector<double> uniform_cell_faces(const FaceProfile& face, int cells);

}  // namespace ringtwist::ringgas::lube
