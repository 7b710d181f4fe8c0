#pragma once
// The needle and thread: taken and moved by the instruments, piercing the
// vessels where the collision stage saw the needle tip cross a surface,
// resting on the jaws and the mat, pulling on the tissue it passes through.
#include "hands.h"
#include "stage_outputs.h"

#include <simcore/runtime/double_buffered.h>
#include <simcore/runtime/stage.h>

namespace simcore {

class TissueStage;

class SutureStage final : public Stage {
public:
    // tissue may be null (a scene without vessels).
    SutureStage(const SceneDef& scene, const Hands& hands, const TissueStage* tissue);
    // Where the needle tip crossed surfaces, once the collision stage exists (none: no piercing).
    void connect(const DoubleBuffered<CollisionOutput>* collision) { collision_ = collision; }
    std::string_view name() const override { return "suture"; }
    void attach(const StepPhase& phase) override { out_.attach(&phase); }
    void step(const StepContext& ctx) override;
    void flip() override { out_.flip(); }
    void reset() override;
    std::uint64_t stateHash() const override;

    const DoubleBuffered<SutureOutput>& output() const { return out_; }

    // Every pierce so far with where it holds the thread now (while the loop is idle).
    struct Pierce {
        double t = 0.0;  // s, step of the crossing (-1: pierced by the scene before the run)
        int vessel = -1;
        bool entering = true;
        bool active = false;  // false: the thread slid out
        int piece = 0;
        double s = 0.0;  // mm along the piece
    };
    std::vector<Pierce> pierces() const;
    const Suture& suture() const { return suture_; }
    const SutureObjectDef& def() const { return def_; }

private:
    struct Hold {
        GraspLatch latch;
        int kind = 0;          // 0 nothing, 1 needle, 2 thread (SutureOutput::holding)
        int constraint = -1;
        Pose needleInTool;     // needle: its pose in the tool frame
        Vec3 contact_tool = Vec3::Zero();  // thread: held point, tool frame
    };
    void updateEnvironment(const StepContext& ctx);
    void updateHands(const StepContext& ctx, SutureOutput& out);
    void addPierces(const StepContext& ctx, SutureOutput& out);
    void passHoles();
    void fillOutput(const StepContext& ctx, SutureOutput& out);
    NeedlePose currentNeedlePose() const;
    // The scene's pre-pierced walls (SutureObjectDef::prePierced), at reset.
    void prePierce();
    bool finiteState() const;

    SutureObjectDef def_;
    Hands hands_;
    const TissueStage* tissue_;
    const DoubleBuffered<CollisionOutput>* collision_ = nullptr;
    std::vector<int> vessels_;  // vessels the thread interacts with
    std::string name_;
    double floorZ_mm_;
    Suture suture_;
    std::array<Hold, kInstrumentCount> holds_;
    std::vector<int> pierceIds_;
    std::vector<Pierce> pierceLog_;  // t, vessel, entering of each pierceIds_ entry
    DoubleBuffered<SutureOutput> out_;
    // The stage as it was before this step: a step that leaves a non-finite node
    // or needle pose is undone to it (numerical_recovery).
    struct Backup {
        Suture suture;
        std::array<Hold, kInstrumentCount> holds;
        std::vector<int> pierceIds;
        std::vector<Pierce> pierceLog;
    };
    Backup backup_;
};

}  // namespace simcore
