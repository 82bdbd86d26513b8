// The vector paths and their run-time choice (see vector_path.hpp).
#include "engine/vector_path.hpp"

#include <cstdlib>
#include <string>

#include "engine/definitions.hpp"

namespace repose::engine {

const char* to_string(VectorPath path) {
  switch (path) {
    case VectorPath::scalar:
      return "scalar";
    case VectorPath::sse2:
      return "sse2";
    case VectorPath::avx2:
      return "avx2";
    case VectorPath::avx512:
      return "avx512";
  }
  return "scalar";
}

std::optional<VectorPath> parse_vector_path(std::string_view name) {
  for (VectorPath p : kVectorPaths) {
    if (name == to_string(p)) return p;
  }
  return std::nullopt;
}

bool vector_path_supported(VectorPath path) {
  switch (path) {
    case VectorPath::scalar:
      return true;
#if REPOSE_X86_LANES
    case VectorPath::sse2:
      return true;  // part of x86-64
    case VectorPath::avx2:
      return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
    case VectorPath::avx512:
      return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq") &&
             __builtin_cpu_supports("avx512vl");
#else
    default:
      return false;
#endif
  }
  return false;
}

VectorPath best_vector_path() {
  // Measured on the lift (bench/peers/lammps_lift.sh, docs/performance.md): AVX-512, then AVX2.
  for (VectorPath p : {VectorPath::avx512, VectorPath::avx2, VectorPath::sse2}) {
    if (vector_path_supported(p)) return p;
  }
  return VectorPath::scalar;
}

VectorPath default_vector_path() {
  const char* forced = std::getenv("REPOSE_VECTOR_PATH");
  if (forced == nullptr || *forced == '\0') return best_vector_path();
  const std::optional<VectorPath> path = parse_vector_path(forced);
  if (!path) {
    throw DefinitionError("REPOSE_VECTOR_PATH", "'" + std::string(forced) +
                                                    "' is not a vector path (scalar, sse2, avx2 "
                                                    "or avx512)");
  }
  if (!vector_path_supported(*path)) {
    throw DefinitionError("REPOSE_VECTOR_PATH",
                          std::string(forced) + ": this CPU (or this build) cannot run it");
  }
  return *path;
}

}  // namespace repose::engine
