// Which code evaluates the contact law in the force pass, and the disks' kick, drift and finish:
// the CPU's vector units, chosen at run time (issue 23).
//
// Paths: `scalar` evaluates one pair after another (the law's particle_contact) and one disk
// after another; `sse2`, `avx2` and `avx512` evaluate consecutive list entries in batches, in the
// lanes of the instruction set (engine/laws/linear_lanes.hpp), and the disks' own work likewise
// (engine/particle_lanes.hpp), where the law has such a loop (the linear rolling van der Waals
// law does; the others always take the scalar path). Every path gives the same bits: the same
// state hash, trajectories and checkpoints, so the choice is about speed alone.
//
// The default is the fastest path the CPU has; the environment variable REPOSE_VECTOR_PATH
// (scalar | sse2 | avx2 | avx512) forces one, for tests and benchmarks, and a path the CPU lacks
// is refused with an error naming the variable.
#pragma once

#include <optional>
#include <string_view>

namespace repose::engine {

enum class VectorPath { scalar, sse2, avx2, avx512 };

inline constexpr VectorPath kVectorPaths[] = {VectorPath::scalar, VectorPath::sse2,
                                              VectorPath::avx2, VectorPath::avx512};

const char* to_string(VectorPath path);
std::optional<VectorPath> parse_vector_path(std::string_view name);

// Whether this CPU (and this build) can run the path.
bool vector_path_supported(VectorPath path);
// The fastest supported path.
VectorPath best_vector_path();
// REPOSE_VECTOR_PATH if set (throws DefinitionError("REPOSE_VECTOR_PATH", ...) for an unknown
// name or a path the CPU lacks), else best_vector_path(). Read at each call.
VectorPath default_vector_path();

// Calls the one of a loop's three builds, for SSE2, AVX2 and AVX-512, that the path names (the
// SSE2 build for the scalar path, which callers take on their own).
template <class Arg>
void call_for_path(VectorPath path, void (*sse2)(Arg), void (*avx2)(Arg), void (*avx512)(Arg),
                   Arg arg) {
  switch (path) {
    case VectorPath::avx512:
      avx512(arg);
      return;
    case VectorPath::avx2:
      avx2(arg);
      return;
    case VectorPath::sse2:
    case VectorPath::scalar:
      break;
  }
  sse2(arg);
}

}  // namespace repose::engine
