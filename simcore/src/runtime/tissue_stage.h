#pragma once
// The vessels: grasp and poke by the instruments, the thread's pull on the
// tissue, and a quasi-static solve per step for each vessel something acts on.
// A vessel nothing has touched since it came to rest sleeps.
#include "hands.h"
#include "stage_outputs.h"

#include <simcore/runtime/double_buffered.h>
#include <simcore/runtime/stage.h>
#include <simcore/tissue/quasi_static.h>
#include <simcore/tissue/vessel_builder.h>

#include <memory>

namespace simcore {

class TissueStage final : public Stage {
public:
    TissueStage(const SceneDef& scene, const Hands& hands);
    // The thread's output, once the suture stage exists (none: a scene without a thread).
    void connect(const DoubleBuffered<SutureOutput>* suture) { suture_ = suture; }
    std::string_view name() const override { return "tissue"; }
    void attach(const StepPhase& phase) override { out_.attach(&phase); }
    void step(const StepContext& ctx) override;
    void flip() override { out_.flip(); }
    void reset() override;
    std::uint64_t stateHash() const override;

    const DoubleBuffered<TissueOutput>& output() const { return out_; }
    int vesselCount() const { return static_cast<int>(vessels_.size()); }
    const std::string& vesselName(int v) const { return vessels_[v].name; }
    const MassSpringTemplate& mesh(int v) const { return vessels_[v].built.mesh; }
    const VesselDef& vesselDef(int v) const { return vessels_[v].def; }
    const VesselLayout& layout(int v) const { return vessels_[v].built.layout; }

private:
    struct Vessel {
        std::string name;
        VesselDef def;
        BuiltVessel built;
        MassSpringState settled;  // equilibrium under gravity: the start state
        MassSpringState state;
        std::unique_ptr<QuasiStaticSolver> solver;
        std::vector<Vec3> lastForces;  // external forces of the last solve, uN
        bool forcesZero = true;        // state.externalForces is all zero
        bool lastForcesZero = true;    // and lastForces
        bool awake = false;            // the last solve still moved nodes
        double strain = 0.0;           // largest link strain of the current shape
        int unchangedSteps = 0;        // consecutive steps in which nothing moved it
        std::vector<Vec3> chunkCentre; // bounding spheres of runs of nodes (applyPokes), mm
        std::vector<double> chunkRadius;
        bool chunksValid = false;      // they bound the current positions
    };
    struct Grip {
        GraspLatch latch;
        std::vector<std::pair<int, GraspedNode>> nodes;  // (vessel, node)
    };
    void applyGrips(const StepContext& ctx, std::vector<std::uint8_t>& touched, TissueOutput& out);
    void applyPokes(const StepContext& ctx, std::vector<std::vector<std::int32_t>>& poked, std::vector<std::uint8_t>& touched);
    bool applyForces(int v);
    void publish(int v, TissueOutput& out);
    double maxStrain(const Vessel& ves) const;

    Hands hands_;
    const DoubleBuffered<SutureOutput>* suture_ = nullptr;
    TissueSolverDef solverDef_;
    Vec3 gravity_;
    std::vector<Vessel> vessels_;
    std::array<Grip, kInstrumentCount> grips_;
    std::vector<std::int32_t> pokeCandidates_;  // applyPokes() workspace: nodes near a jaw
    std::vector<Vec3> pokeCandidatePoints_;     // and their positions
    DoubleBuffered<TissueOutput> out_;
};

}  // namespace simcore
