#pragma once
#include <stdexcept>
#include <string>

namespace simcore {

// Thrown when a definition struct (VesselDef, SutureDef, SceneDef, ...) is refused.
// The message names the field and the reason, e.g.
// "VesselDef.wallThickness_mm: must be below outerRadius_mm (0.5), got 0.6".
class DefinitionError : public std::invalid_argument {
public:
    DefinitionError(const std::string& field, const std::string& reason)
        : std::invalid_argument(field + ": " + reason), field_(field) {}
    const std::string& field() const { return field_; }

private:
    std::string field_;
};

}  // namespace simcore
