// The linear law over many pairs at once, compiled for avx2: 4 doubles per vector (see
// linear_lanes.hpp).
#define REPOSE_LANES_FUNCTION linear_pairs_avx2
#define REPOSE_LANES_WIDTH 4
#include "engine/laws/linear_lanes_kernel.inc"
