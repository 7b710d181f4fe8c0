#pragma once
// Pivot calibration: the tool tip rests in a divot while the tool pivots. For
// every sensor pose (R_i, p_i) the tip is at the same scene point:
//   R_i * tipOffset + p_i = pivot
// Stacked over all poses this is an over-determined linear system in the six
// unknowns (tipOffset, pivot), solved in the least-squares sense.
#include <simcore/tracker/tracker_sample.h>

#include <vector>

namespace simcore {

struct PivotCalibration {
    Vec3 tipOffset_mm = Vec3::Zero();  // tip in the sensor frame, mm
    Vec3 pivot_mm = Vec3::Zero();      // pivot point in the tracker frame, mm
    double rmsResidual_mm = 0.0;       // RMS distance of the per-pose tip positions from the pivot, mm
    bool wellPosed = false;            // false when the poses do not rotate enough to separate the unknowns
};

// Needs at least 3 poses with rotations about two different axes; fewer or
// degenerate poses give wellPosed = false.
PivotCalibration calibratePivot(const std::vector<Pose>& sensorPoses);

}  // namespace simcore
