#pragma once
// Where the viewport's newest snapshot comes from. The runtime's triple buffer
// implements this after merging; the viewing mode uses a static scene. Called
// on the GUI thread once per displayed frame; must never block on a step.
#include <simcore/runtime/render_snapshot.h>

#include <cstdint>

namespace ui {

class SnapshotSource {
public:
    virtual ~SnapshotSource() = default;
    // Id of the newest published snapshot (0: none yet). Cheap.
    virtual std::uint64_t newestId() const = 0;
    // Copies the newest snapshot into `out` if its id differs from out.id;
    // returns whether it did.
    virtual bool newest(simcore::RenderSnapshot& out) = 0;
};

}  // namespace ui
