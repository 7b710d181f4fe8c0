#include "surface_mesh.h"

#include <Qt3DCore/QAttribute>
#include <Qt3DCore/QBuffer>
#include <Qt3DCore/QGeometry>
#include <Qt3DRender/QGeometryRenderer>
#include <Qt3DRender/QMaterial>

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace ui::viewport {

namespace {
constexpr int kFloatsPerVertex = 6;  // position, normal
constexpr int kStride = kFloatsPerVertex * int(sizeof(float));
}  // namespace

SurfaceMesh::SurfaceMesh(Qt3DCore::QEntity* parent, Qt3DRender::QMaterial* material)
    : entity_(new Qt3DCore::QEntity(parent))
{
    auto* geometry = new Qt3DCore::QGeometry(entity_);
    vertexBuffer_ = new Qt3DCore::QBuffer(geometry);
    indexBuffer_ = new Qt3DCore::QBuffer(geometry);

    positionAttr_ = new Qt3DCore::QAttribute(geometry);
    positionAttr_->setName(Qt3DCore::QAttribute::defaultPositionAttributeName());
    positionAttr_->setVertexBaseType(Qt3DCore::QAttribute::Float);
    positionAttr_->setVertexSize(3);
    positionAttr_->setAttributeType(Qt3DCore::QAttribute::VertexAttribute);
    positionAttr_->setBuffer(vertexBuffer_);
    positionAttr_->setByteStride(kStride);
    positionAttr_->setByteOffset(0);

    normalAttr_ = new Qt3DCore::QAttribute(geometry);
    normalAttr_->setName(Qt3DCore::QAttribute::defaultNormalAttributeName());
    normalAttr_->setVertexBaseType(Qt3DCore::QAttribute::Float);
    normalAttr_->setVertexSize(3);
    normalAttr_->setAttributeType(Qt3DCore::QAttribute::VertexAttribute);
    normalAttr_->setBuffer(vertexBuffer_);
    normalAttr_->setByteStride(kStride);
    normalAttr_->setByteOffset(3 * sizeof(float));

    indexAttr_ = new Qt3DCore::QAttribute(geometry);
    indexAttr_->setAttributeType(Qt3DCore::QAttribute::IndexAttribute);
    indexAttr_->setVertexBaseType(Qt3DCore::QAttribute::UnsignedInt);
    indexAttr_->setBuffer(indexBuffer_);

    geometry->addAttribute(positionAttr_);
    geometry->addAttribute(normalAttr_);
    geometry->addAttribute(indexAttr_);

    auto* renderer = new Qt3DRender::QGeometryRenderer(entity_);
    renderer->setPrimitiveType(Qt3DRender::QGeometryRenderer::Triangles);
    renderer->setGeometry(geometry);
    entity_->addComponent(renderer);
    entity_->addComponent(material);
}

SurfaceMesh::~SurfaceMesh() { delete entity_; }

void SurfaceMesh::setTopology(const std::vector<std::uint32_t>& globalIndices)
{
    std::unordered_map<std::uint32_t, std::uint32_t> localOf;
    globalOfLocal_.clear();
    localIndices_.clear();
    localIndices_.reserve(globalIndices.size());
    for (std::uint32_t g : globalIndices) {
        auto [it, inserted] = localOf.try_emplace(g, std::uint32_t(globalOfLocal_.size()));
        if (inserted) globalOfLocal_.push_back(g);
        localIndices_.push_back(it->second);
    }
    indexBuffer_->setData(QByteArray(reinterpret_cast<const char*>(localIndices_.data()),
                                     qsizetype(localIndices_.size() * sizeof(std::uint32_t))));
    indexAttr_->setCount(uint(localIndices_.size()));
    positionAttr_->setCount(uint(globalOfLocal_.size()));
    normalAttr_->setCount(uint(globalOfLocal_.size()));
    uploaded_ = false;  // the vertex layout changed: the next positions are uploaded
}

bool SurfaceMesh::setPositions(const std::vector<float>& objectPositions)
{
    // A node that did not move keeps its normal and its bytes on the GPU: a sleeping
    // vessel, or one the snapshot copied unchanged, costs a comparison, not an upload.
    const std::size_t n = globalOfLocal_.size();
    gathered_.resize(3 * n);
    for (std::size_t i = 0; i < n; ++i) {
        const float* p = &objectPositions[3 * std::size_t(globalOfLocal_[i])];
        std::copy(p, p + 3, gathered_.begin() + std::ptrdiff_t(3 * i));
    }
    if (uploaded_ && gathered_ == uploadedPositions_) return false;
    uploadedPositions_.swap(gathered_);
    uploaded_ = true;

    // A fresh array rather than writing into the one Qt3D still shares: writing would
    // first copy the old bytes (implicit sharing detaches).
    QByteArray bytes(qsizetype(n) * kStride, Qt::Uninitialized);
    auto* v = reinterpret_cast<float*>(bytes.data());
    for (std::size_t i = 0; i < n; ++i) {
        float* out = v + kFloatsPerVertex * i;
        std::copy_n(&uploadedPositions_[3 * i], 3, out);
        out[3] = out[4] = out[5] = 0.f;
    }
    // Smooth normals: area-weighted sum of the face normals around each vertex.
    for (std::size_t t = 0; t + 2 < localIndices_.size(); t += 3) {
        float* a = v + kFloatsPerVertex * localIndices_[t];
        float* b = v + kFloatsPerVertex * localIndices_[t + 1];
        float* c = v + kFloatsPerVertex * localIndices_[t + 2];
        const float e1[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
        const float e2[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
        const float nrm[3] = {e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]};
        for (float* w : {a, b, c})
            for (int k = 0; k < 3; ++k) w[3 + k] += nrm[k];
    }
    for (std::size_t i = 0; i < n; ++i) {
        float* nrm = v + kFloatsPerVertex * i + 3;
        const float len = std::sqrt(nrm[0] * nrm[0] + nrm[1] * nrm[1] + nrm[2] * nrm[2]);
        if (len > 0.f)
            for (int k = 0; k < 3; ++k) nrm[k] /= len;
    }
    vertexBuffer_->setData(bytes);
    return true;
}

}  // namespace ui::viewport
