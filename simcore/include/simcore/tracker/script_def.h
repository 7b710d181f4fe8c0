#pragma once
// A scripted tracker run: keyframes per instrument, interpolated in time.
// curriculum/script_loader.h reads it from the documented JSON format.
#include <simcore/tracker/tracker_sample.h>

#include <cstdint>
#include <vector>

namespace simcore {

struct Keyframe {
    double time_s = 0.0;   // s from the start of the run
    Pose pose;             // mm, unit quaternion
    double jaw = 1.0;      // 0 closed .. 1 open
};

struct InstrumentScript {
    Instrument instrument = Instrument::Left;
    std::vector<Keyframe> keyframes;   // strictly increasing time_s
};

struct ScriptDef {
    enum class Interpolation : std::uint8_t { Linear, CatmullRom };
    Interpolation interpolation = Interpolation::Linear;  // position; orientation is always slerp
    double sampleRate_hz = 100.0;                         // samples emitted per instrument per second, Hz
    std::vector<InstrumentScript> instruments;
};

// Throws DefinitionError on empty scripts, unordered keyframes, rates <= 0, jaw outside [0, 1].
void validate(const ScriptDef& def);

// The scripted pose at time t (clamped to the keyframe range).
TrackerSample evaluate(const InstrumentScript& script, ScriptDef::Interpolation interp, double t);

// End time of the script (latest keyframe), s.
double scriptEnd_s(const ScriptDef& def);

}  // namespace simcore
