#include "hands.h"

namespace simcore {

Hands handsOf(const SceneDef& scene)
{
    Hands hands{};
    for (const auto& ins : scene.instruments) {
        Hand& h = hands[static_cast<int>(ins.hand)];
        h.def = &ins;
        h.touchesSuture = scene.suture && interacts(scene, ins.name, scene.suture->name);
        for (int v = 0; v < static_cast<int>(scene.vessels.size()); ++v)
            if (interacts(scene, ins.name, scene.vessels[v].name)) h.vessels.push_back(v);
    }
    return hands;
}

ThreadTarget threadTarget(const Hand& hand, const InstrumentState& st, const SutureOutput& suture)
{
    ThreadTarget out;
    if (!hand.def || !st.valid) return out;
    if (hand.touchesSuture) {
        for (int p = 0; p < static_cast<int>(suture.pieces.size()); ++p) {
            const auto hit = selectThreadPoint(hand.def->tool, st.pose, st.jaw, suture.pieces[p]);
            if (!hit) continue;
            out.piece = p;
            out.grasp = *hit;
            out.target = (p == 0 && suture.needlePresent && hit->segment < suture.needleEdges) ? GraspTarget::Needle
                                                                                              : GraspTarget::Thread;
            return out;
        }
    }
    if (!hand.vessels.empty()) out.target = GraspTarget::Tissue;
    return out;
}

}  // namespace simcore
