#include "bvhsim/traversal/piecewise_trace.h"

#include <future>
#include <utility>

namespace bvhsim::traversal {
namespace {

struct Piece {
    std::vector<BvhTraversalRay> rays;
    TraversalResult result;
};

void produce(TraversalBackend& backend, const NodeImageView& image, const MakePiece& make,
             size_t index, Piece& piece) {
    traversal::TraversalOptions options;
    options.record_streams = true;
    piece.rays = make(index);
    if (piece.rays.empty()) {  // no launch for nothing (the opencl backend needs rays)
        piece.result.hits.clear();
        piece.result.counters.clear();
        piece.result.stream_offsets.assign(1, 0);
        piece.result.stream_pointers.clear();
        return;
    }
    backend.trace(image, piece.rays, options, piece.result);
}

}  // namespace

size_t piece_count(size_t items, size_t items_per_piece) {
    return (items + items_per_piece - 1) / items_per_piece;
}

void trace_in_pieces(TraversalBackend& backend, const NodeImageView& image, size_t pieces,
                     const MakePiece& make, const TakePiece& take) {
    if (pieces == 0) return;
    Piece current, next;
    produce(backend, image, make, 0, current);
    for (size_t k = 0; k < pieces; ++k) {
        std::future<void> ahead;
        if (k + 1 < pieces) {
            ahead = std::async(std::launch::async,
                               [&, k] { produce(backend, image, make, k + 1, next); });
        }
        take(k, current.rays, current.result);  // on a throw, ~future waits for `ahead`
        if (ahead.valid()) ahead.get();
        std::swap(current, next);
    }
}

}  // namespace bvhsim::traversal
