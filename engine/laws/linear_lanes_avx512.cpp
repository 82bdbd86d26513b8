// The linear law over many pairs at once, compiled for avx512: 8 doubles per vector (see
// linear_lanes.hpp).
#define REPOSE_LANES_FUNCTION linear_pairs_avx512
#define REPOSE_LANES_WIDTH 8
#include "engine/laws/linear_lanes_kernel.inc"
