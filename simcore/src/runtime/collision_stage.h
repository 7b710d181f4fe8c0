#pragma once
// Collision for what the scene's interaction table names: the needle tip swept
// against the vessels it may pierce (entry and exit faces, in time order) and
// instrument against instrument. Stages that act on contact read the output a
// step later, as the threading contract requires.
#include "hands.h"
#include "stage_outputs.h"

#include <simcore/runtime/double_buffered.h>
#include <simcore/runtime/stage.h>

namespace simcore {

class TissueStage;
class SutureStage;

class CollisionStage final : public Stage {
public:
    CollisionStage(const SceneDef& scene, const Hands& hands, const TissueStage* tissue, const SutureStage* suture);
    std::string_view name() const override { return "collision"; }
    void attach(const StepPhase& phase) override { out_.attach(&phase); }
    void step(const StepContext& ctx) override;
    void flip() override { out_.flip(); }
    void reset() override;
    std::uint64_t stateHash() const override;

    const DoubleBuffered<CollisionOutput>& output() const { return out_; }
    // True when the table gives this stage anything to do.
    static bool needed(const SceneDef& scene);

private:
    void build();
    void placeInstruments(const StepContext& ctx);
    void setVesselPositions(int v, const std::vector<Vec3>& x);

    const SceneDef& scene_;
    Hands hands_;
    const TissueStage* tissue_;
    const SutureStage* suture_;
    std::unique_ptr<CollisionWorld> world_;
    std::vector<int> vesselObject_;          // world object of each vessel, -1 when absent
    std::vector<std::vector<Vec3>> vesselSeen_;           // each vessel's positions as the world last saw them
    std::vector<std::vector<std::int32_t>> vesselMoved_;  // nodes that changed since, this step
    int needleObject_ = -1;
    std::vector<Vec3> needleTip_;            // the tip edge's two nodes
    Vec3 prevTip_ = Vec3::Zero();            // the tip at the last step
    std::array<int, kInstrumentCount> instrumentObject_{-1, -1};
    std::array<std::vector<Vec3>, kInstrumentCount> instrumentVertices_;
    bool instrumentsTouching_ = false;
    DoubleBuffered<CollisionOutput> out_;
};

}  // namespace simcore
