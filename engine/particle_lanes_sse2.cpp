// The particles' own work over many disks at once, compiled for sse2: 2 doubles per vector (see
// particle_lanes.hpp).
#define REPOSE_DRIFT_FUNCTION drift_sse2
#define REPOSE_FINISH_FUNCTION finish_sse2
#define REPOSE_LANES_WIDTH 2
#include "engine/particle_lanes_kernel.inc"
