#pragma once
// A SnapshotSource without a simulation: the scene at rest with both instruments,
// moved only by mouse/keyboard commands (each applied command publishes a new
// id). With `animated`, every poll publishes a new snapshot whose vessel nodes
// ripple and whose instruments circle: no physics, a load for measuring the
// display with per-frame vertex uploads.
#include "instrument_command.h"
#include "snapshot_source.h"

#include <QElapsedTimer>
#include <QObject>

namespace ui {

class StaticSnapshotSource : public QObject, public SnapshotSource {
    Q_OBJECT
public:
    explicit StaticSnapshotSource(simcore::RenderSnapshot snapshot, QObject* parent = nullptr);

    void setAnimated(bool animated);
    std::uint64_t newestId() const override;
    bool newest(simcore::RenderSnapshot& out) override;
    const simcore::RenderSnapshot& current() const { return snapshot_; }

public slots:
    void apply(const ui::InstrumentCommand& command);

private:
    simcore::RenderSnapshot snapshot_;
    simcore::RenderSnapshot rest_;
    bool animated_ = false;
    QElapsedTimer clock_;
};

}  // namespace ui
