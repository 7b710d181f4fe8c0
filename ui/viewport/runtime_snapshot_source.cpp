#include "runtime_snapshot_source.h"

namespace ui {

std::uint64_t RuntimeSnapshotSource::newestId() const
{
    // acquire() only swaps the consumer's slot; the buffer is the consumer's own.
    buffer_.acquire();
    return buffer_.front().id;
}

bool RuntimeSnapshotSource::newest(simcore::RenderSnapshot& out)
{
    buffer_.acquire();
    const simcore::RenderSnapshot& s = buffer_.front();
    if (s.id == 0 || s.id == out.id) return false;
    out = s;
    return true;
}

}  // namespace ui
