#pragma once
// Emits samples of a ScriptDef at its sample rate on its own thread, running
// ahead of the simulation (deterministic: samples are a function of time only).
#include <simcore/tracker/script_def.h>
#include <simcore/tracker/tracker_source.h>

#include <thread>

namespace simcore {

class ScriptedSource final : public TrackerSource {
public:
    explicit ScriptedSource(ScriptDef def);  // validates
    ~ScriptedSource() override;
    void start(SourceClock clock) override;
    void stop() override;
    bool deterministic() const override { return true; }
    double end_s() const override { return end_; }

private:
    ScriptDef def_;
    double end_ = 0.0;
    std::jthread thread_;
};

}  // namespace simcore
