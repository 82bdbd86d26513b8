// The particles' own work over many disks at once, compiled for avx2: 4 doubles per vector (see
// particle_lanes.hpp).
#define REPOSE_DRIFT_FUNCTION drift_avx2
#define REPOSE_FINISH_FUNCTION finish_avx2
#define REPOSE_LANES_WIDTH 4
#include "engine/particle_lanes_kernel.inc"
