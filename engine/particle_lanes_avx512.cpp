// The particles' own work over many disks at once, compiled for avx512: 8 doubles per vector (see
// particle_lanes.hpp).
#define REPOSE_DRIFT_FUNCTION drift_avx512
#define REPOSE_FINISH_FUNCTION finish_avx512
#define REPOSE_LANES_WIDTH 8
#include "engine/particle_lanes_kernel.inc"
