#include <simcore/tracker/pivot_calibration.h>

#include <Eigen/Dense>

namespace simcore {

PivotCalibration calibratePivot(const std::vector<Pose>& poses)
{
    PivotCalibration out;
    const Eigen::Index n = static_cast<Eigen::Index>(poses.size());
    if (n < 3) return out;
    Eigen::MatrixXd A(3 * n, 6);
    Eigen::VectorXd b(3 * n);
    for (Eigen::Index i = 0; i < n; ++i) {
        const Eigen::Matrix3d R = poses[static_cast<std::size_t>(i)].orientation.normalized().toRotationMatrix();
        A.block<3, 3>(3 * i, 0) = R;
        A.block<3, 3>(3 * i, 3) = -Eigen::Matrix3d::Identity();
        b.segment<3>(3 * i) = -poses[static_cast<std::size_t>(i)].position_mm;
    }
    // SVD rather than normal equations: a poorly spread recording shows up as a
    // small singular value instead of a silently wrong answer.
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(A, Eigen::ComputeThinU | Eigen::ComputeThinV);
    const auto& sv = svd.singularValues();
    out.wellPosed = sv(5) > 1e-3 * sv(0);
    const Eigen::VectorXd x = svd.solve(b);
    out.tipOffset_mm = x.segment<3>(0);
    out.pivot_mm = x.segment<3>(3);
    double sum = 0;
    for (const Pose& p : poses) sum += (p.orientation.normalized() * out.tipOffset_mm + p.position_mm - out.pivot_mm).squaredNorm();
    out.rmsResidual_mm = std::sqrt(sum / static_cast<double>(n));
    return out;
}

}  // namespace simcore
