// The linear law over many pairs (and particle-wall contacts) at once, compiled for avx512: 8
// doubles per vector (see linear_lanes.hpp).
#define REPOSE_LANES_FUNCTION linear_pairs_avx512
#define REPOSE_LANES_WIDTH 8
#define REPOSE_WALLS_FUNCTION linear_walls_avx512
#include "engine/laws/linear_lanes_kernel.inc"
#include "engine/laws/linear_wall_lanes_kernel.inc"
