#pragma once
// The collision benchmark on a shipped scene's real meshes as they deform in a
// simulation run: the scene's stages run with an autopilot, and from a chosen
// moment each step's vessel nodes, needle, thread and instrument poses are
// kept for the engines to replay.
#include "bench_collision_scene.h"

#include <QString>

namespace microsim::bench::collision {

struct RecordedRun {
    std::vector<RecordedFrame> frames;
    std::vector<Tri> triangles;  // the vessels' shared layout
    QString description;
};

// vesselNodes > 0 rebuilds both vessels at about that many nodes each (same
// length, radius and wall; rings and nodes per ring scaled together).
RecordedRun recordRun(const QString& scene, const QString& autopilot, double from_s, int steps, int vesselNodes = 0);

}  // namespace microsim::bench::collision
