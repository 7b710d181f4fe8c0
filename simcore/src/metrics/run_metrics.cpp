#include <simcore/metrics/run_metrics.h>

#include <algorithm>

namespace simcore {

void RunMetrics::reset() { *this = RunMetrics(def_); }

void RunMetrics::observeStep(double time_s, double dt_s, const InstrumentStates& instruments, double maxTissueStrain)
{
    time_s_ = time_s;
    maxStrain_ = std::max(maxStrain_, maxTissueStrain);
    for (int h = 0; h < kInstrumentCount; ++h) {
        const InstrumentState& st = instruments[h];
        if (!st.present || !st.valid) {
            havePrev_[h] = false;
            continue;
        }
        if (havePrev_[h]) path_mm_[h] += (st.pose.position_mm - prev_[h]).norm();
        else windowStart_[h] = st.pose.position_mm;
        prev_[h] = st.pose.position_mm;
        havePrev_[h] = true;
    }
    windowElapsed_s_ += dt_s;
    if (windowElapsed_s_ + 1e-12 < def_.window_s) return;
    bool anyMoving = false;
    for (int h = 0; h < kInstrumentCount; ++h) {
        bool moving = false;
        if (havePrev_[h]) {
            const double speed = (prev_[h] - windowStart_[h]).norm() / windowElapsed_s_;
            moving = speed > def_.movingSpeed_mm_per_s;
            windowStart_[h] = prev_[h];
        }
        if (moving && !moving_[h]) ++movements_[h];
        moving_[h] = moving;
        anyMoving = anyMoving || moving;
    }
    if (!anyMoving) idle_s_ += windowElapsed_s_;
    windowElapsed_s_ = 0.0;
}

void RunMetrics::observeEvent(const SimEvent& e)
{
    const std::string& t = e.type;
    if (t == "tissue_over_strain") ++overStrain_;
    else if (t == "tissue_tear") ++tears_;
    else if (t == "thread_break") ++breaks_;
    else if (t == "needle_drop") ++drops_;
    else if (t == "knot_slipped") ++knotSlips_;
    else if (t == "instrument_collision") ++instrumentCollisions_;
    else if (t == "numerical_recovery") ++recoveries_;
    else if (t == "tracker_dropout") ++dropouts_;
    else if (t == "needle_entry") {
        ++entries_;
        entryAngles_.push_back(e.number("angle_error_deg"));
    } else if (t == "needle_exit") {
        ++exits_;
        exitAngles_.push_back(e.number("angle_error_deg"));
    } else if (t == "grasp") {
        ++grasps_;
        if (e.text("object") == "needle") ++needleGrasps_;
    }
}

std::vector<MetricValue> RunMetrics::values() const
{
    return {
        {"time_s", "s", time_s_},
        {"path_length_left_mm", "mm", path_mm_[0]},
        {"path_length_right_mm", "mm", path_mm_[1]},
        {"movements_left", "count", movements_[0]},
        {"movements_right", "count", movements_[1]},
        {"idle_time_s", "s", idle_s_},
        {"max_tissue_strain", "", maxStrain_},
        {"tissue_over_strain_events", "count", overStrain_},
        {"tissue_tears", "count", tears_},
        {"thread_breaks", "count", breaks_},
        {"needle_drops", "count", drops_},
        {"knot_slips", "count", knotSlips_},
        {"needle_grasps", "count", needleGrasps_},
        {"grasps", "count", grasps_},
        {"needle_entries", "count", entries_},
        {"needle_exits", "count", exits_},
        {"needle_entry_angle_error_deg", "deg", entryAngles_},
        {"needle_exit_angle_error_deg", "deg", exitAngles_},
        {"instrument_collisions", "count", instrumentCollisions_},
        {"tracker_dropouts", "count", dropouts_},
        {"numerical_recoveries", "count", recoveries_},
    };
}

}  // namespace simcore
