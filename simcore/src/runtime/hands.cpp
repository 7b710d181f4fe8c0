#include "hands.h"

#include <Eigen/SVD>

#include <cmath>
#include <numbers>

namespace simcore {

Hands handsOf(const SceneDef& scene)
{
    Hands hands{};
    for (const auto& ins : scene.instruments) {
        Hand& h = hands[static_cast<int>(ins.hand)];
        h.def = &ins;
        h.touchesSuture = scene.suture && interacts(scene, ins.name, scene.suture->name);
        for (int v = 0; v < static_cast<int>(scene.vessels.size()); ++v)
            if (interacts(scene, ins.name, scene.vessels[v].name)) h.vessels.push_back(v);
    }
    return hands;
}

ThreadTarget threadTarget(const Hand& hand, const InstrumentState& st, const SutureOutput& suture)
{
    ThreadTarget out;
    if (!hand.def || !st.valid) return out;
    if (hand.touchesSuture) {
        for (int p = 0; p < static_cast<int>(suture.pieces.size()); ++p) {
            const auto& piece = suture.pieces[p];
            const auto hit = selectThreadPoint(hand.def->tool, st.pose, st.jaw, piece);
            if (!hit) continue;
            out.piece = p;
            out.grasp = *hit;
            // A free end between the jaws is what the surgeon took: the node
            // between them nearest the end (within kEndReach_mm), not a point
            // of the loose tail nearer the tips, which would leave it hanging.
            constexpr double kEndReach_mm = 0.3;
            double arc = 0.0;
            for (int i = static_cast<int>(piece.size()) - 1; i >= 1 && arc <= kEndReach_mm; --i) {
                const Vec3 q = toToolFrame(st.pose, piece[i]);
                if (betweenJaws(hand.def->tool, st.jaw, q)) {
                    out.grasp.segment = i - 1;
                    out.grasp.t = 1.0;
                    out.grasp.point = piece[i];
                    out.grasp.contact_tool = Vec3(q.x(), q.y(), 0.0);
                    break;
                }
                arc += (piece[i] - piece[i - 1]).norm();
            }
            out.target = (p == 0 && suture.needlePresent && hit->segment < suture.needleEdges) ? GraspTarget::Needle
                                                                                              : GraspTarget::Thread;
            return out;
        }
    }
    if (!hand.vessels.empty()) out.target = GraspTarget::Tissue;
    return out;
}

NeedlePose needlePoseFromPolygon(const SutureDef& def, const std::vector<Vec3>& piece0, int needleEdges)
{
    const double R = needleRadius(def);
    const double theta = 2.0 * std::numbers::pi * def.needleArcFraction;
    const int n = needleEdges + 1;
    Vec3 cl = Vec3::Zero(), cw = Vec3::Zero();
    std::vector<Vec3> local(n);
    for (int k = 0; k < n; ++k) {
        const double phi = theta * k / needleEdges;
        local[k] = Vec3(R * std::cos(phi), R * std::sin(phi), 0.0);
        cl += local[k];
        cw += piece0[k];
    }
    cl /= n;
    cw /= n;
    Eigen::Matrix3d h = Eigen::Matrix3d::Zero();
    for (int k = 0; k < n; ++k) h += (local[k] - cl) * (piece0[k] - cw).transpose();
    Eigen::JacobiSVD<Eigen::Matrix3d> svd(h, Eigen::ComputeFullU | Eigen::ComputeFullV);
    Eigen::Matrix3d v = svd.matrixV();
    if ((v * svd.matrixU().transpose()).determinant() < 0) v.col(2) *= -1.0;
    const Eigen::Matrix3d r = v * svd.matrixU().transpose();
    NeedlePose pose;
    pose.orientation = Quat(r).normalized();
    pose.position = cw - r * cl;
    return pose;
}

}  // namespace simcore
