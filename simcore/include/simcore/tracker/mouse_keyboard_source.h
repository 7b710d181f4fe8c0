#pragma once
// The GUI's input device as a tracker source: the GUI pushes pose deltas and jaw
// commands from its thread (thread-safe), the source emits the current pose of
// each instrument at a fixed rate, stamped with the source clock.
#include <simcore/tracker/tracker_source.h>

#include <array>
#include <thread>

namespace simcore {

class MouseKeyboardSource final : public TrackerSource {
public:
    explicit MouseKeyboardSource(double rate_hz = 100.0);  // Hz
    ~MouseKeyboardSource() override;
    void start(SourceClock clock) override;
    void stop() override;

    // Thread-safe, from any thread.
    void setPose(Instrument i, const Pose& p);
    // Translation in the scene frame (mm), rotation applied in the tool frame.
    void pushPoseDelta(Instrument i, const Vec3& translation_mm, const Quat& rotation = Quat::Identity());
    void setJaw(Instrument i, double opening);  // clamped to [0, 1]
    Pose pose(Instrument i) const;

private:
    void run(std::stop_token st);
    double period_s_;
    SourceClock clock_;
    mutable std::mutex stateMutex_;
    std::array<Pose, kInstrumentCount> poses_{};
    std::array<double, kInstrumentCount> jaws_{1.0, 1.0};
    std::jthread thread_;
};

}  // namespace simcore
