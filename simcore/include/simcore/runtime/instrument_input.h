#pragma once
// Turns the samples a step consumed into the instrument states of that step:
// interpolation to the step's time, hold-still on dropout, and the events.
#include <simcore/tracker/tracker_sample.h>

#include <array>
#include <cstdint>
#include <deque>
#include <span>
#include <string>
#include <vector>

namespace simcore {

struct InstrumentState {
    Instrument instrument = Instrument::Left;
    Pose pose;                  // scene frame, mm; held at the last valid pose while invalid
    double jaw = 1.0;           // 0 closed .. 1 open
    bool valid = false;         // a tracker drives it and has not dropped out
    bool present = false;       // some sample ever arrived for it
    double lastSample_s = 0.0;  // timestamp of its newest consumed sample, s
};
using InstrumentStates = std::array<InstrumentState, kInstrumentCount>;

struct RuntimeEvent {
    enum class Type : std::uint8_t { TrackerDropout, TrackerRecovered, Lag };
    double t = 0.0;             // simulated time, s
    Type type = Type::TrackerDropout;
    Instrument instrument = Instrument::Left;  // dropout / recovered only
    double value = 0.0;         // lag: seconds behind the wall clock
};
std::string_view eventTypeName(RuntimeEvent::Type t);  // "tracker_dropout", "tracker_recovered", "lag"

struct InstrumentInputDef {
    double dropoutTimeout_s = 0.1;     // a present instrument silent this long is invalid, s
    double interpolationDelay_s = 0.0; // states are the sample stream at t - delay, s (0: newest sample, lowest latency)
};

class InstrumentInput {
public:
    explicit InstrumentInput(const InstrumentInputDef& def = {});  // validates
    // Consumes one step's samples (timestamps <= t, in consumption order) and
    // computes the states at t. Appends dropout / recovery events.
    void consume(double t, std::span<const TrackerSample> samples, std::vector<RuntimeEvent>& events);
    const InstrumentStates& states() const { return states_; }
    void reset();

private:
    InstrumentInputDef def_;
    InstrumentStates states_{};
    std::array<std::deque<TrackerSample>, kInstrumentCount> history_;
    std::array<bool, kInstrumentCount> droppedOut_{false, false};
};

}  // namespace simcore
