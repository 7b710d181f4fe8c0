#pragma once
// One timestamped reading of one instrument, the unit every tracker source
// produces, every step consumes and every recording stores.
#include <simcore/math/vec.h>

#include <cstdint>
#include <string_view>

namespace simcore {

enum class Instrument : std::uint8_t { Left = 0, Right = 1 };
constexpr int kInstrumentCount = 2;

constexpr std::string_view instrumentName(Instrument i) { return i == Instrument::Left ? "left" : "right"; }

struct Pose {
    Vec3 position_mm = Vec3::Zero();       // tool tip in scene frame, mm
    Quat orientation = Quat::Identity();   // tool frame to scene frame (unit quaternion)
};

struct TrackerSample {
    double time_s = 0.0;                   // source time, s (simulated time for scripted/recorded sources)
    Instrument instrument = Instrument::Left;
    Pose pose;
    double jaw = 1.0;                      // jaw opening, 0 closed .. 1 fully open
    bool valid = true;                     // false: the tracker lost the instrument
};

// Linear position, slerp orientation, linear jaw between a (u = 0) and b (u = 1).
TrackerSample interpolate(const TrackerSample& a, const TrackerSample& b, double u);

}  // namespace simcore
