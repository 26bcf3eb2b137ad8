#pragma once
// Where the ring's face touches the bore as the section twists (rolling face contact).
//
// A barrel face is a circular arc of radius rho (FaceProfile: rho = ((h/2)^2 + drop^2) /
// (2 drop)) with its apex, the point whose normal is radial, at (b, z_a). Twisted by phi (outer
// edge up: section point (r, z) about the centroid goes to (r cos phi - z sin phi,
// r sin phi + z cos phi)), the point of the arc nearest the bore is the one whose normal turns
// radial: z = z_a - rho sin phi, r = b - rho (1 - cos phi) in section coordinates. It rolls
// down the profile as the outer edge lifts (by phi rho to first order) and stops at the
// arc's end (the face edge: a corner, which does not roll).
//
// A taper face touches with its lower edge, a corner (rho = 0: the contact point stays, as long
// as phi > -taper angle). A flat face keeps its mid-height contact (rho = 0 here: the lapped face
// of a flat ring is taken to conform to the bore; its edge would carry the load once the
// twist exceeds what the face's running-in wear removes). A [ring.polygon] section keeps its
// named liner contact point.
#include "mesh/cross_section.hpp"
#include "mesh/polygon.hpp"

namespace ringtwist::mesh {

struct FaceContactProfile {
  Point2 apex = Point2::Zero();  ///< contact point at zero twist (section coordinates) [m]
  double radius_m = 0.0;         ///< face radius of curvature at the apex; 0: does not roll
  double z_min_m = 0.0, z_max_m = 0.0;  ///< the arc's extent (section z) [m]
};

/// The profile of a parametric section's face (see above) or of a polygon section.
FaceContactProfile face_contact_profile(const SectionShape& shape, const CrossSection& section);

/// The profile point nearest the bore at twist phi [rad] (section coordinates).
Point2 face_contact_point(const FaceContactProfile& f, double twist_rad);

/// Whether the contact at twist phi lies on the arc (rolls), not at its end.
bool face_contact_rolls(const FaceContactProfile& f, double twist_rad);

}  // namespace ringtwist::mesh
