#pragma once
// What the viewport tests share: the scene they draw, a shown widget, running a
// number of frames, and the vessel's nodes to aim at.
#include <curriculum/scene_loader.h>
#include <simcore/tissue/vessel_builder.h>
#include <ui/viewport/snapshot_source.h>
#include <ui/viewport/viewport_widget.h>

#include "viewport_capture.h"

#include <QtTest>

#include <functional>

namespace test {

// The vessel-handling scene at rest; one vessel, its built mesh for node lookups.
struct VesselScene {
    curriculum::LoadedScene scene = curriculum::loadScene(QStringLiteral("vessel-handling"));
    simcore::BuiltVessel built = simcore::buildVessel(scene.def.vessels.front().vessel);
    simcore::RenderSnapshot snap = simcore::restSnapshot(scene.def);

    const simcore::VesselDef& vessel() const { return scene.def.vessels.front().vessel; }

    // The node of the outer hull at this ring that is highest (faces the microscope).
    int topNode(int ring) const
    {
        const auto& L = built.layout;
        int top = -1;
        double bestZ = -1e9;
        for (int k = 0; k < L.nodesPerRing; ++k) {
            const int i = L.node(0, ring, k);
            if (built.mesh.restPositions[i].z() > bestZ) {
                bestZ = built.mesh.restPositions[i].z();
                top = i;
            }
        }
        return top;
    }
};

// The scene at rest with both instruments at their default pose.
inline simcore::RenderSnapshot sceneWithInstruments()
{
    simcore::RenderSnapshot s = VesselScene().snap;
    s.instruments = simcore::defaultInstruments();
    return s;
}

// Sizes, optionally connects and shows the widget; false if it never got exposed
// (use as QVERIFY(showViewport(...))).
[[nodiscard]] inline bool showViewport(ui::ViewportWidget& w, QSize size, ui::SnapshotSource* source = nullptr)
{
    w.resize(size);
    if (source) w.setSnapshotSource(source);
    w.show();
    return QTest::qWaitForWindowExposed(&w);
}

// Waits for n displayed frames (at most a minute), calling each(newSnapshot) per frame.
[[nodiscard]] inline bool runFrames(ui::ViewportWidget& w, int n, const std::function<void(bool)>& each = {})
{
    int seen = 0;
    auto c = QObject::connect(&w, &ui::ViewportWidget::frameDisplayed, &w, [&](bool fresh) {
        ++seen;
        if (each) each(fresh);
    });
    QDeadlineTimer deadline(60000);
    while (seen < n && !deadline.hasExpired()) QTest::qWait(5);
    QObject::disconnect(c);
    return seen >= n;
}

inline simcore::Vec3 nodePosition(const std::vector<float>& positions, int node)
{
    const std::size_t i = 3 * std::size_t(node);
    return {positions[i], positions[i + 1], positions[i + 2]};
}

}  // namespace test
