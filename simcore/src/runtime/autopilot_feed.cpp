#include <simcore/runtime/autopilot.h>

#include <stdexcept>

namespace simcore {

void AutopilotFeed::samplesFor(std::uint64_t, double t, std::vector<TrackerSample>& out)
{
    if (!sim_) throw std::logic_error("AutopilotFeed: attach() the simulation before running it");
    pilot_.samplesFor(t, *sim_, out);
}

}  // namespace simcore
