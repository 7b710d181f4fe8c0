#pragma once
// The collision benchmark on a shipped scene's real meshes as they deform in a
// simulation run: the scene's stages run with an autopilot, and in chosen windows
// each step's vessel nodes, needle, thread and instrument poses are kept for the
// engines to replay. The simulation runs lockstep from t = 0 to the end of the
// last window; frames are copied only inside the windows.
#include "bench_collision_scene.h"

#include <QString>

namespace microsim::bench::collision {

struct RecordWindow {
    double from_s = 0;  // s, simulated time of the window's first timed step
    int steps = 100;    // timed steps (1 ms each)
};

struct RecordedRun {
    // Per window: one lead frame (the step before from_s, RecordedFrame::lead,
    // replayed untimed so that the window's first step has its real previous
    // shapes), then `steps` frames.
    std::vector<RecordedFrame> frames;
    std::vector<Tri> triangles;  // the vessels' shared layout
    QString description;         // scene, node count, autopilot, each window with the autopilot's phase
};

// vesselNodes > 0 rebuilds both vessels at about that many nodes each (same
// length, radius and wall; rings and nodes per ring scaled together).
RecordedRun recordRun(const QString& scene, const QString& autopilot, const std::vector<RecordWindow>& windows,
                      int vesselNodes = 0);

}  // namespace microsim::bench::collision
