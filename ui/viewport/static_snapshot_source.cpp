#include "static_snapshot_source.h"

#include <QQuaternion>

#include <cmath>

namespace ui {

StaticSnapshotSource::StaticSnapshotSource(simcore::RenderSnapshot snapshot, QObject* parent)
    : QObject(parent), snapshot_(std::move(snapshot)), rest_(snapshot_)
{
    if (snapshot_.id == 0) snapshot_.id = 1;
    clock_.start();
}

void StaticSnapshotSource::setAnimated(bool animated) { animated_ = animated; }

std::uint64_t StaticSnapshotSource::newestId() const { return animated_ ? snapshot_.id + 1 : snapshot_.id; }

bool StaticSnapshotSource::newest(simcore::RenderSnapshot& out)
{
    if (animated_) {
        const double t = double(clock_.nsecsElapsed()) * 1e-9;
        snapshot_.time_s = t;
        for (std::size_t o = 0; o < snapshot_.objects.size() && o < rest_.objects.size(); ++o) {
            const std::vector<float>& r = rest_.objects[o].positions;
            std::vector<float>& p = snapshot_.objects[o].positions;
            for (std::size_t i = 0; i + 2 < p.size(); i += 3)  // a travelling 0.1 mm ripple in z
                p[i + 2] = r[i + 2] + 0.1f * float(std::sin(2.0 * r[i] + 6.0 * t));
        }
        for (std::size_t k = 0; k < snapshot_.instruments.size() && k < rest_.instruments.size(); ++k) {
            auto& pos = snapshot_.instruments[k].pose.position_mm;
            const auto& r0 = rest_.instruments[k].pose.position_mm;
            pos[0] = r0[0] + 0.5 * std::cos(2.0 * t + double(k));
            pos[1] = r0[1] + 0.5 * std::sin(2.0 * t + double(k));
            snapshot_.instruments[k].jawOpening_rad = 0.2 + 0.15 * std::sin(3.0 * t);
        }
        ++snapshot_.id;
    }
    if (out.id == snapshot_.id) return false;
    out = snapshot_;
    return true;
}

void StaticSnapshotSource::apply(const InstrumentCommand& command)
{
    if (command.instrument < 0 || std::size_t(command.instrument) >= snapshot_.instruments.size()) return;
    simcore::RenderInstrument& in = snapshot_.instruments[std::size_t(command.instrument)];
    for (int k = 0; k < 3; ++k) in.pose.position_mm[std::size_t(k)] += double(command.translation_mm[k]);
    const float angle = command.rotation_rad.length();
    if (angle > 0.f) {
        const auto& q = in.pose.orientation_wxyz;
        const QQuaternion turned =
            (QQuaternion::fromAxisAndAngle(command.rotation_rad / angle, qRadiansToDegrees(angle)) *
             QQuaternion(float(q[0]), float(q[1]), float(q[2]), float(q[3])))
                .normalized();
        in.pose.orientation_wxyz = {turned.scalar(), turned.x(), turned.y(), turned.z()};
    }
    in.jawOpening_rad = command.jawOpening_rad;
    ++snapshot_.id;
}

}  // namespace ui
