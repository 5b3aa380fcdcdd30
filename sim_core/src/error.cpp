#include "marops/core/error.hpp"

namespace marops {

const char* to_string(ErrorCategory category) {
  switch (category) {
    case ErrorCategory::config: return "configuration error";
    case ErrorCategory::model: return "model error";
    case ErrorCategory::solver: return "solver error";
    case ErrorCategory::io: return "I/O error";
    case ErrorCategory::usage: return "usage error";
  }
  return "error";
}

}  // namespace marops
