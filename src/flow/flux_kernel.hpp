#pragma once
// The numerical fluxes of one direction's faces as a kernel over plain views (core/for_each.hpp): MUSCL
// reconstruction of the primitives to the face (flow/muscl.hpp), then Roe or Steger-Warming. The scheme
// and the limiter are template parameters, chosen once per call by face_fluxes (one switch outside the
// loops), so the face loop holds no runtime choice. Both schemes run along each i-line a register of faces
// at a time (flow/lanes.hpp), by the same operations as one face.

#include "core/ghosted_array.hpp"
#include "core/index_box.hpp"
#include "flow/face_flux.hpp"
#include "flow/schemes.hpp"

namespace freeflight::flow {

// Direction d's faces: face (i, j, k) lies between cells (i, j, k) - e_d and (i, j, k).
struct FaceFluxViews {
  ArrayView<const double> w;      // primitives, 5 comps, cells with their two ghost layers
  ArrayView<const double> area;   // area vectors S of direction d's faces, 3 comps, face layout
  ArrayView<const double> gflux;  // grid fluxes x_t . S, 1 comp, face layout
  ArrayView<double> flux;         // out: the numerical flux, 5 comps, face layout
  int d = 0;
};

// The fluxes of the faces of `faces` (indices in the face layout).
void face_fluxes(const FaceFluxViews& v, Scheme scheme, Limiter limiter, const FluxParams& prm,
                 const IndexBox& faces);

}  // namespace freeflight::flow
