#pragma once
// The instruments of a scene by tracker hand, and the one rule every stage
// applies when jaws close, so the tissue and suture stages agree on what a
// hand took without talking to each other during a step.
#include "stage_outputs.h"

#include <simcore/runtime/instrument_input.h>
#include <simcore/scene_def.h>
#include <simcore/tools/tool_actions.h>

#include <array>
#include <optional>

namespace simcore {

struct Hand {
    const InstrumentObjectDef* def = nullptr;  // null: no instrument on this hand
    bool touchesSuture = false;                // the table joins it with the suture
    std::vector<int> vessels;                  // vessels the table joins it with
};
using Hands = std::array<Hand, kInstrumentCount>;

Hands handsOf(const SceneDef& scene);

// A closing jaw takes the needle or thread when a piece of it lies between the
// jaws (it is what the surgeon aims at), otherwise tissue.
enum class GraspTarget : std::uint8_t { None, Needle, Thread, Tissue };

struct ThreadTarget {
    GraspTarget target = GraspTarget::None;
    int piece = 0;
    ThreadGrasp grasp;  // for Thread / Needle: the point between the jaws
};

ThreadTarget threadTarget(const Hand& hand, const InstrumentState& st, const SutureOutput& suture);

// Recovers the rigid needle's pose from its published polygon (tip first): the
// least-squares rotation of the needle's local arc onto the points. The suture
// stage asks Suture::needlePose; an autopilot sees only what is published.
NeedlePose needlePoseFromPolygon(const SutureDef& def, const std::vector<Vec3>& piece0, int needleEdges);

}  // namespace simcore
