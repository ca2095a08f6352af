// A batch traced piece by piece with its instruction streams recorded, each piece handed to a
// consumer (the timing model) while the next one is traced on a second thread: the traversal
// hides behind the consumer, and memory holds two pieces' streams instead of the batch's
// (isa_model/timing/README.md, "Frames and dispatches": the model takes streams as they come).
#pragma once

#include <cstddef>
#include <functional>
#include <vector>

#include "bvhsim/traversal/traversal_backend.h"

namespace bvhsim::traversal {

/// Rays per piece: large enough that a piece's traversal keeps every core busy, small enough
/// that two pieces' streams stay a few tens of MB.
inline constexpr size_t kPieceRays = size_t{1} << 15;

/// The rays of piece k (any count, also none).
using MakePiece = std::function<std::vector<BvhTraversalRay>(size_t piece)>;
/// Takes piece k's rays and their results (hits, counters, streams), pieces in order.
using TakePiece = std::function<void(size_t piece, const std::vector<BvhTraversalRay>& rays,
                                     const TraversalResult& result)>;

/// Traces pieces 0 .. pieces - 1 with `backend` (streams recorded) and gives each to `take` in
/// order; `make` and the traversal of piece k + 1 run on another thread during take(k). The
/// backend is used by one thread at a time. Exceptions from either side reach the caller.
void trace_in_pieces(TraversalBackend& backend, const NodeImageView& image, size_t pieces,
                     const MakePiece& make, const TakePiece& take);

/// Pieces of kPieceRays items (at least one item each) that cover `items`.
size_t piece_count(size_t items, size_t items_per_piece = kPieceRays);

}  // namespace bvhsim::traversal
