#include "rhocop/core/version.hpp"

namespace rhocop {

std::string_view version() noexcept {
  return RHOCOP_VERSION_STRING;
}

}  // namespace rhocop
