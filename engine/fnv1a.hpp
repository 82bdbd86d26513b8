// FNV-1a, 64 bits: the one hash of Repose, for state hashes (World::state_hash) and the
// fingerprints of configurations and studies (which checkpoints and results belong to). Not a
// cryptographic hash: it tells builds, states and inputs apart, it does not authenticate them.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>

namespace repose::engine {

class Fnv1a {
 public:
  void mix(const void* data, std::size_t bytes) {
    const auto* c = static_cast<const unsigned char*>(data);
    for (std::size_t k = 0; k < bytes; ++k) {
      h_ ^= c[k];
      h_ *= kPrime;
    }
  }
  void mix(std::string_view text) { mix(text.data(), text.size()); }
  std::uint64_t value() const { return h_; }
  // The value as 16 lower-case hex digits.
  std::string hex() const {
    char text[24];
    std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(h_));
    return text;
  }

 private:
  static constexpr std::uint64_t kOffsetBasis = 1469598103934665603ull;
  static constexpr std::uint64_t kPrime = 1099511628211ull;
  std::uint64_t h_ = kOffsetBasis;
};

}  // namespace repose::engine
