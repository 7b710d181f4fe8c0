#pragma once
// The measures of a run, computed from the events and the instrument states
// at every step boundary (never from wall-clock time), so a replay of the
// same samples gives the same values. Definitions and units: README, "Metrics".
#include <simcore/runtime/instrument_input.h>
#include <simcore/runtime/sim_event.h>

#include <array>
#include <cstdint>
#include <string>
#include <variant>
#include <vector>

namespace simcore {

struct MetricValue {
    std::string name;  // stable JSON key
    std::string unit;  // "mm", "s", "deg", "count", "" (dimensionless)
    std::variant<double, std::int64_t, std::vector<double>, std::vector<std::string>> value;
};

struct RunMetricsDef {
    // Hand motion is judged over windows of this length (a 100 Hz tracker moves a
    // pose every 10 ms; a 1 ms step alone would see jumps and pauses), s.
    double window_s = 0.02;
    // A hand moving faster than this over a window is moving; slower, still, mm/s.
    // Microsurgical hand motion is ~1-10 mm/s at the instrument tip.
    double movingSpeed_mm_per_s = 0.5;
};

class RunMetrics {
public:
    explicit RunMetrics(const RunMetricsDef& def = {}) : def_(def) {}
    void reset();
    // Once per step boundary, in step order.
    void observeStep(double time_s, double dt_s, const InstrumentStates& instruments, double maxTissueStrain);
    void observeEvent(const SimEvent& e);
    std::vector<MetricValue> values() const;

private:
    RunMetricsDef def_;
    double time_s_ = 0.0;
    std::array<double, kInstrumentCount> path_mm_{0.0, 0.0};
    std::array<std::int64_t, kInstrumentCount> movements_{0, 0};
    std::array<bool, kInstrumentCount> moving_{false, false};
    std::array<bool, kInstrumentCount> havePrev_{false, false};
    std::array<Vec3, kInstrumentCount> prev_{Vec3::Zero(), Vec3::Zero()};
    std::array<Vec3, kInstrumentCount> windowStart_{Vec3::Zero(), Vec3::Zero()};
    double windowElapsed_s_ = 0.0;
    double idle_s_ = 0.0;
    double maxStrain_ = 0.0;
    std::int64_t overStrain_ = 0, tears_ = 0, breaks_ = 0, drops_ = 0, entries_ = 0, exits_ = 0, knotSlips_ = 0;
    std::int64_t instrumentCollisions_ = 0, grasps_ = 0, needleGrasps_ = 0, recoveries_ = 0, dropouts_ = 0;
    std::vector<double> entryAngles_, exitAngles_;
};

}  // namespace simcore
