#pragma once
// One surface of one drawn object as a Qt3D entity: its own vertex buffer
// (positions and smooth normals of the nodes it uses, so that creases between
// surfaces, e.g. at the cut end, stay sharp) and an index buffer uploaded only
// when the topology changes.
#include <simcore/runtime/render_snapshot.h>

#include <Qt3DCore/QEntity>

#include <vector>

namespace Qt3DCore {
class QAttribute;
class QBuffer;
}  // namespace Qt3DCore
namespace Qt3DRender {
class QMaterial;
}

namespace ui::viewport {

class SurfaceMesh {
public:
    SurfaceMesh(Qt3DCore::QEntity* parent, Qt3DRender::QMaterial* material);
    ~SurfaceMesh();
    SurfaceMesh(const SurfaceMesh&) = delete;
    SurfaceMesh& operator=(const SurfaceMesh&) = delete;

    // New triangles (global node indices of the object).
    void setTopology(const std::vector<std::uint32_t>& globalIndices);
    // New node positions of the whole object (x, y, z per node). Recomputes the
    // normals and uploads only if a node of this surface moved; returns whether it did.
    bool setPositions(const std::vector<float>& objectPositions);

    Qt3DCore::QEntity* entity() const { return entity_; }
    int triangleCount() const { return int(localIndices_.size() / 3); }

private:
    Qt3DCore::QEntity* entity_;
    Qt3DCore::QBuffer* vertexBuffer_;
    Qt3DCore::QBuffer* indexBuffer_;
    Qt3DCore::QAttribute* positionAttr_;
    Qt3DCore::QAttribute* normalAttr_;
    Qt3DCore::QAttribute* indexAttr_;
    std::vector<std::uint32_t> globalOfLocal_;  // object node index of each local vertex
    std::vector<std::uint32_t> localIndices_;
    std::vector<float> uploadedPositions_;  // x, y, z per local vertex, as last uploaded
    std::vector<float> gathered_;           // scratch, kept to avoid allocating per frame
    bool uploaded_ = false;
};

}  // namespace ui::viewport
