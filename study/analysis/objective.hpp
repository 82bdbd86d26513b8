// The objective of a study's response: Taguchi's smaller-, larger- or nominal-the-best.
#pragma once

namespace repose::study {

enum class Objective { smaller, larger, nominal };

inline const char* to_string(Objective objective) {
  switch (objective) {
    case Objective::smaller:
      return "smaller";
    case Objective::larger:
      return "larger";
    case Objective::nominal:
      return "nominal";
  }
  return "?";
}

}  // namespace repose::study
