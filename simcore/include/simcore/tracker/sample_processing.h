#pragma once
// Per-source conditioning of raw tracker readings: calibration (tracker frame to
// scene), motion scaling (microsurgery works at 1/5 to 1/10 of hand motion) and a
// One Euro jitter filter. All of it is a function of the samples' timestamps only.
#include <simcore/tracker/tracker_sample.h>

#include <array>

namespace simcore {

// One Euro filter (Casiez, Roussel, Vogel, CHI 2012): a low-pass whose cut-off
// rises with speed, so slow hands lose jitter and fast hands lose no latency.
struct OneEuroDef {
    bool enabled = false;
    double minCutoff_hz = 1.0;      // cut-off at rest, Hz
    double beta = 0.05;             // cut-off increase per unit speed, s/mm (position) or s/rad (orientation)
    double derivativeCutoff_hz = 1.0;  // cut-off of the speed estimate, Hz
};

struct SampleProcessingDef {
    Eigen::Isometry3d calibration = Eigen::Isometry3d::Identity();  // tracker frame to scene frame, mm
    Vec3 tipOffset_mm = Vec3::Zero();  // tool tip in the sensor's frame (from pivot calibration), mm
    double motionScale = 1.0;          // scene motion per tracker motion, dimensionless (0.1..1)
    Vec3 scaleCenter_mm = Vec3::Zero();  // scene point that stays fixed under scaling, mm
    OneEuroDef filter;
};

// Throws DefinitionError for a non-positive scale or filter frequencies.
void validate(const SampleProcessingDef& def);

class OneEuroFilter {
public:
    explicit OneEuroFilter(const OneEuroDef& def = {}) : def_(def) {}
    // Filters one sample at time t (s). The first call passes the value through.
    Vec3 filter(double t, const Vec3& x);
    Quat filter(double t, const Quat& q);
    void reset() { havePos_ = haveRot_ = false; }

private:
    static double alpha(double cutoff_hz, double dt);
    OneEuroDef def_;
    bool havePos_ = false, haveRot_ = false;
    double tPos_ = 0, tRot_ = 0;
    Vec3 xPrev_ = Vec3::Zero(), dxPrev_ = Vec3::Zero();
    Quat qPrev_ = Quat::Identity();
    double dqPrev_ = 0;
};

class SampleProcessor {
public:
    explicit SampleProcessor(const SampleProcessingDef& def);
    // Applies tip offset, calibration, scaling and filter (per instrument).
    TrackerSample process(const TrackerSample& raw);

private:
    SampleProcessingDef def_;
    std::array<OneEuroFilter, kInstrumentCount> filters_;
};

}  // namespace simcore
