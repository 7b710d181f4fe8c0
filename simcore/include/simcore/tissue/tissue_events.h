#pragma once
// Events a tissue step reports. Read them after the step, as a plain array that
// stays valid until the next step (Box2D's habit).
#include <cstdint>

namespace simcore {

struct TissueEvent {
    enum class Kind : std::uint8_t {
        Tear,         // a link exceeded its failure strain and was removed
        OverStrain,   // a link crossed its damage strain (below failure)
        StepRetried,  // the stability guard rolled a step back and retried it
        StepFailed,   // the guard gave up: the state was restored to the step's start
    };
    Kind kind = Kind::Tear;
    std::int32_t link = -1;   // link index (Tear, OverStrain), else -1
    double strain = 0.0;      // engineering strain of the link, dimensionless
    std::int32_t retries = 0; // retries used (StepRetried, StepFailed)
};

}  // namespace simcore
