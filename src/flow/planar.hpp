#pragma once
// The two-dimensional path: a block one cell thick between two symmetry planes is a planar flow, and is
// solved as one. Its span faces (the k-faces) carry the mirror image of the cell on either side, so their
// two fluxes are the same p S and cancel exactly; the path forms neither them nor their Jacobians, nor
// counts their spectral radii in the local time step: the residual is the three-dimensional one bit for
// bit, the operator and the local steps those of the planar equations (the converged answer is the same;
// the iterates are not). A grid one cell thick has twice as many k-faces as cells: half of its faces, their
// fluxes and Jacobians, are saved, and a third of the sweep's block products.
//
// Exactly planar, no tolerance: the k-faces of both planes equal, each along one coordinate axis a (the
// other two components zero), the i- and j-faces with a zero a-component, no grid flux through the
// planes, and a free stream with no velocity along a. Anything else (a wedge, a sideslip, a grid that
// moves out of its plane) keeps the three-dimensional path.

#include <vector>

#include "core/block5.hpp"
#include "flow/flow_block.hpp"
#include "flow/solver.hpp"

namespace freeflight::flow {

// Whether `fb` is planar (its ghost rules brought up to date).
Span span_of(FlowBlock& fb, const Vec5& freestream);

// The coordinate axis a planar block's span faces lie across (0, 1, 2 for x, y, z).
int span_axis(const FlowBlock& fb);

// Every block's span for the sub-iteration to come: span_of, or three_d for all when
// num.two_dimensional is off. A block is looked at again only when the free stream or its grid's pose or
// speeds changed since the last look (FlowBlock::span_looked_with).
void refresh_spans(std::vector<FlowBlock>& blocks, const Numerics& num, const Vec5& freestream);

}  // namespace freeflight::flow
