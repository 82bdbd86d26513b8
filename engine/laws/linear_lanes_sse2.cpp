// The linear law over many pairs (and particle-wall contacts) at once, compiled for sse2: 2 doubles
// per vector (see linear_lanes.hpp).
#define REPOSE_LANES_FUNCTION linear_pairs_sse2
#define REPOSE_LANES_WIDTH 2
#define REPOSE_WALLS_FUNCTION linear_walls_sse2
#include "engine/laws/linear_lanes_kernel.inc"
#include "engine/laws/linear_wall_lanes_kernel.inc"
