#pragma once
#include <string_view>

namespace simcore {

// Version of the physics library; stored with every attempt and recording so that
// a score can be traced to the code that produced it.
constexpr std::string_view version() { return SIMCORE_VERSION_STRING; }

}  // namespace simcore
