#pragma once
// Piston-ring cross-sections (SPEC 3.2) as polygons with named corners.
//
// Section coordinates [m]: r radial, measured outward from the ring's inner face (r = 0 at
// the groove side, r = radial width at the liner side); z axial, up from the bottom face.
// The polygon is counter-clockwise: bottom face, outer face, top face, inner face.
//
// Named corners are the four extreme points that can touch the groove flanks: outer-top,
// outer-bottom, inner-top, inner-bottom (for a bevel or step, the end of the flat flank face);
// the liner contact point is where the face touches the bore: the barrel apex, the lower edge of
// a taper face, mid-height of a flat face.
#include <string>
#include <vector>

#include "mesh/polygon.hpp"

namespace ringtwist::mesh {

enum class FaceShape { Flat, Taper, Barrel };
enum class InnerFeatureKind { None, Bevel, Step };
enum class Side { Top, Bottom };

struct FaceProfile {
  FaceShape shape = FaceShape::Flat;
  double taper_angle_rad = 0.0;  ///< Taper: face inclination; the lower edge touches the bore
  double barrel_drop_m = 0.0;    ///< Barrel: radial recess of the face edges for a centred apex
  double barrel_apex_height_m = -1.0;  ///< Barrel: apex height above the bottom (< 0: mid-height)
  int barrel_segments = 16;            ///< polygon segments approximating the arc
};

struct InnerFeature {
  InnerFeatureKind kind = InnerFeatureKind::None;
  Side side = Side::Top;
  double width_m = 0.0;  ///< radial size of the bevel/step, from the inner face
  double depth_m = 0.0;  ///< axial size of the bevel/step, from the flank face
};

/// A section given directly as a polygon, with its named points.
struct PolygonSection {
  std::vector<Point2> vertices;                                              ///< counter-clockwise
  int outer_top = -1, outer_bottom = -1, inner_top = -1, inner_bottom = -1;  ///< vertex indices
  Point2 liner_contact = Point2::Zero();
};

struct SectionShape {
  double radial_width_m = 0.0;
  double height_m = 0.0;
  FaceProfile face;
  InnerFeature inner;
  PolygonSection polygon;  ///< used instead of the parametric shape when it has vertices
};

struct CrossSection {
  std::vector<Point2> polygon;  ///< counter-clockwise
  Point2 outer_top, outer_bottom, inner_top, inner_bottom;
  Point2 liner_contact;
  double radial_width_m = 0.0;
  double height_m = 0.0;
};

/// Builds the polygon. Throws CaseError (mesh/ring_case.hpp) naming the case-file field and
/// its allowed range (a bevel wider than the section, a barrel drop that does not fit, a
/// self-intersecting polygon, ...).
CrossSection make_cross_section(const SectionShape& shape);

/// Builds a section from an arbitrary counter-clockwise polygon and its named points;
/// throws std::invalid_argument if the polygon is self-intersecting or clockwise.
CrossSection cross_section_from_polygon(std::vector<Point2> ccw, const Point2& outer_top,
                                        const Point2& outer_bottom, const Point2& inner_top,
                                        const Point2& inner_bottom, const Point2& liner_contact);

}  // namespace ringtwist::mesh
