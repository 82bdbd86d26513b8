// What this build of Repose is: its version, and a fingerprint of the sources of the engine and the
// study layer, the compiler and its options (computed at build time by
// cmake/build_fingerprint.cmake). A checkpoint continues a run bit for bit only in the build that
// wrote it: another compiler, other options (-march=native, say) or a changed source round
// differently, so a checkpoint records the fingerprint and another build refuses it.
#pragma once

#include <string_view>

namespace repose::study {

std::string_view repose_version();     // the project's version, "0.1.0"
std::string_view build_fingerprint();  // 16 hexadecimal digits

}  // namespace repose::study
