#pragma once
// Display frame statistics. A frame counts for the fps report only when it
// showed a snapshot id it had not shown before: with a static scene that count
// stays at one, however fast the screen redraws.
#include <cstdint>
#include <deque>
#include <vector>

namespace ui {

struct FpsReport {
    double fps_mean = 0.0;  // new-snapshot frames per second of display time
    double fps_p5 = 0.0;    // 5th percentile of 1 / interval between new-snapshot frames
    int frames = 0;         // frames that showed a new snapshot
    int displayedFrames = 0;  // all frames drawn
};

class FrameStats {
public:
    void frame(double time_s, bool newSnapshot);
    FpsReport report() const;
    // All frames drawn in the last second.
    double displayFps() const;
    // New-snapshot frames in the last second.
    double snapshotFps() const;
    void reset();

private:
    double first_s_ = -1.0, last_s_ = 0.0;
    int displayed_ = 0;
    std::vector<double> newTimes_;
    std::deque<double> recentAll_, recentNew_;
};

}  // namespace ui
