#pragma once
// The runtime benchmark on the shipped scenes' real stages: how many 1 ms steps
// per wall-clock second the tissue, suture and collision stages of a scene
// manage in lockstep and threaded, while an autopilot works in it.
#include <QJsonArray>

namespace microsim::bench::runtime {

// seconds: simulated time per run. Sets *identical false when a threaded run's
// final state differs from the lockstep run's.
QJsonArray sceneThroughput(double seconds, bool* identical);

}  // namespace microsim::bench::runtime
