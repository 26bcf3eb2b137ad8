#include "studies/engine_setup.hpp"

#include "mesh/ring_placement.hpp"

namespace ringtwist::studies {

ringgas::EngineCase prepare_engine(ringgas::EngineCase e, AreaLibrary& library) {
  for (ringgas::RingInPack& r : e.rings) {
    mesh::validate(r.ring);
    if (r.mass_kg == 0.0) r.mass_kg = mesh::ring_placement(r.ring).mass_kg;
    // A no-twist ring in a distorted bore needs the matrices for its face path
    // (area_face_m2): their flank areas stay unused, its position gives those.
    const bool face_path = !r.ring.bore_distortion.empty();
    if ((r.mode == ringgas::RingMode::Twist || face_path) && !r.areas)
      r.areas = library.get(r.ring);
  }
  ringgas::validate(e);
  return e;
}

}  // namespace ringtwist::studies
