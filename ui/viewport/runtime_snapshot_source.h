#pragma once
// The running simulation's snapshots, read wait-free from its triple buffer on
// the GUI thread: the display never waits for a step, a step never for the display.
#include "snapshot_source.h"

#include <simcore/runtime/triple_buffer.h>

namespace ui {

class RuntimeSnapshotSource final : public SnapshotSource {
public:
    explicit RuntimeSnapshotSource(simcore::TripleBuffer<simcore::RenderSnapshot>& buffer) : buffer_(buffer) {}
    std::uint64_t newestId() const override;
    bool newest(simcore::RenderSnapshot& out) override;

private:
    simcore::TripleBuffer<simcore::RenderSnapshot>& buffer_;
};

}  // namespace ui
