#include <simcore/definition_error.h>
#include <simcore/tissue/force_model.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace simcore {

ForceModel::ForceModel(const MassSpringTemplate& mesh, const Vec3& gravity)
    : mesh_(&mesh), gravity_(gravity)
{
    validate(mesh);
    const std::size_t L = mesh.linkCount();
    i_.resize(L);
    j_.resize(L);
    l0_.resize(L);
    k_.resize(L);
    b_.resize(L);
    damage_.resize(L);
    failure_.resize(L);
    for (std::size_t l = 0; l < L; ++l) {
        const StiffnessLaw& law = mesh.laws[mesh.linkLaw[l]];
        i_[l] = mesh.links[l][0];
        j_[l] = mesh.links[l][1];
        l0_[l] = mesh.restLengths[l];
        k_[l] = law.k0 * mesh.linkScale[l];
        b_[l] = law.kind == StiffnessLaw::Kind::Exponential ? law.stiffening : 0.0;
        damage_[l] = law.damageStrain;
        failure_[l] = law.failureStrain;
    }
    shortest_ = l0_.empty() ? std::numeric_limits<double>::infinity() : *std::min_element(l0_.begin(), l0_.end());
}

LinkTension ForceModel::tension(std::size_t l, double len) const
{
    const double d = len - l0_[l];
    if (d <= 0.0 || b_[l] == 0.0) return {k_[l] * d, k_[l]};
    // T = k0 exp(b e) d with e = d / l0; dT/dl = k0 exp(b e) (1 + b e).
    const double be = b_[l] * d / l0_[l];
    const double s = k_[l] * std::exp(be);
    return {s * d, s * (1.0 + be)};
}

void ForceModel::checkExternal(const std::vector<Vec3>& external) const
{
    if (external.empty()) return;
    if (external.size() != nodeCount())
        throw DefinitionError("MassSpringState.externalForces",
                              "has " + std::to_string(external.size()) + " entries for "
                                  + std::to_string(nodeCount()) + " nodes (empty means none)");
    for (std::size_t a = 0; a < external.size(); ++a)
        if (!external[a].allFinite())
            throw DefinitionError("MassSpringState.externalForces[" + std::to_string(a) + "]", "not finite");
}

void ForceModel::forces(const std::vector<Vec3>& x, const std::vector<std::uint8_t>& broken,
                        std::vector<Vec3>& f, const std::vector<Vec3>& external) const
{
    checkExternal(external);
    const std::size_t n = nodeCount();
    f.resize(n);
    for (std::size_t a = 0; a < n; ++a) f[a] = mesh_->masses[a] * gravity_;
    if (!external.empty())
        for (std::size_t a = 0; a < n; ++a) f[a] += external[a];
    for (std::size_t l = 0; l < i_.size(); ++l) {
        if (broken[l]) continue;
        const Vec3 d = x[j_[l]] - x[i_[l]];
        const double len = d.norm();
        const Vec3 fl = (tension(l, len).tension / len) * d;
        f[i_[l]] += fl;
        f[j_[l]] -= fl;
    }
}

namespace {

// Elastic energy of T = k0 exp(a d) d for d > 0 (a = b / l0): k0 (e^{ad}(d/a - 1/a^2) + 1/a^2).
double exponentialEnergy(double k0, double a, double d)
{
    const double ad = a * d;
    if (ad < 1e-3) return k0 * d * d * (0.5 + ad / 3.0 + ad * ad / 8.0 + ad * ad * ad / 30.0);
    return k0 * (std::exp(ad) * (d / a - 1.0 / (a * a)) + 1.0 / (a * a));
}

}  // namespace

double ForceModel::potentialEnergy(const std::vector<Vec3>& x, const std::vector<std::uint8_t>& broken,
                                   const std::vector<Vec3>& external) const
{
    checkExternal(external);
    double e = elasticEnergy(x, broken);
    for (std::size_t a = 0; a < nodeCount(); ++a) e -= mesh_->masses[a] * gravity_.dot(x[a]);
    if (!external.empty())
        for (std::size_t a = 0; a < nodeCount(); ++a) e -= external[a].dot(x[a]);
    return e;
}

double ForceModel::elasticEnergy(const std::vector<Vec3>& x, const std::vector<std::uint8_t>& broken) const
{
    double e = 0.0;
    for (std::size_t l = 0; l < i_.size(); ++l) {
        if (broken[l]) continue;
        const double d = (x[j_[l]] - x[i_[l]]).norm() - l0_[l];
        if (d <= 0.0 || b_[l] == 0.0)
            e += 0.5 * k_[l] * d * d;
        else
            e += exponentialEnergy(k_[l], b_[l] / l0_[l], d);
    }
    return e;
}

double ForceModel::kineticEnergy(const std::vector<Vec3>& v) const
{
    double e = 0.0;
    for (std::size_t a = 0; a < nodeCount(); ++a) e += 0.5 * mesh_->masses[a] * v[a].squaredNorm();
    return e;
}

ForceModel::Residual ForceModel::residual(const MassSpringState& s) const
{
    checkExternal(s.externalForces);
    const std::size_t n = nodeCount();
    std::vector<Vec3> f(n);
    std::vector<double> mag(n);
    const bool ext = !s.externalForces.empty();
    for (std::size_t a = 0; a < n; ++a) {
        f[a] = mesh_->masses[a] * gravity_;
        mag[a] = f[a].norm();
        if (ext) {
            f[a] += s.externalForces[a];
            mag[a] += s.externalForces[a].norm();
        }
    }
    for (std::size_t l = 0; l < i_.size(); ++l) {
        if (s.broken[l]) continue;
        const Vec3 d = s.positions[j_[l]] - s.positions[i_[l]];
        const double len = d.norm();
        const double t = tension(l, len).tension;
        f[i_[l]] += (t / len) * d;
        f[j_[l]] -= (t / len) * d;
        mag[i_[l]] += std::abs(t);
        mag[j_[l]] += std::abs(t);
    }
    double r2 = 0.0, s2 = 0.0;
    for (std::size_t a = 0; a < n; ++a) {
        if (s.constrained(*mesh_, a)) continue;
        r2 += f[a].squaredNorm();
        s2 += mag[a] * mag[a];
    }
    return {std::sqrt(r2), std::sqrt(s2)};
}

namespace {

// H = T' u u^T + (T / l) (I - u u^T), element by element in raw loops: the ci build
// keeps Eigen's assertions, which made the 3x3 expression cost twice the link's
// length, tension and exp together. Same operations in the same order as the
// expression, so the same bits.
void linkBlock(const Vec3& d, double len, const LinkTension& t, bool project, Eigen::Matrix3d& h)
{
    const double u[3] = {d[0] / len, d[1] / len, d[2] / len};
    double g = t.tension / len;
    if (project) g = std::max(g, 0.0);
    double* m = h.data();  // column-major
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r) {
            const double uu = u[r] * u[c];
            m[3 * c + r] = t.slope * uu + g * ((r == c ? 1.0 : 0.0) - uu);
        }
}

Eigen::Matrix3d linkBlock(const Vec3& d, double len, const LinkTension& t, bool project)
{
    Eigen::Matrix3d h;
    linkBlock(d, len, t, project, h);
    return h;
}

}  // namespace

Eigen::SparseMatrix<double> ForceModel::stiffness(const std::vector<Vec3>& x, const std::vector<std::uint8_t>& broken,
                                                  const std::vector<int>& dof, int dofCount, bool projectSpd) const
{
    std::vector<Eigen::Triplet<double>> trip;
    trip.reserve(i_.size() * 36);
    auto add = [&](int a, int b, const Eigen::Matrix3d& h, double sign) {
        for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 3; ++c) trip.emplace_back(3 * a + r, 3 * b + c, sign * h(r, c));
    };
    for (std::size_t l = 0; l < i_.size(); ++l) {
        if (broken[l]) continue;
        const int a = dof[i_[l]], b = dof[j_[l]];
        if (a < 0 && b < 0) continue;
        const Vec3 d = x[j_[l]] - x[i_[l]];
        const double len = d.norm();
        const Eigen::Matrix3d h = linkBlock(d, len, tension(l, len), projectSpd);
        if (a >= 0) add(a, a, h, 1.0);
        if (b >= 0) add(b, b, h, 1.0);
        if (a >= 0 && b >= 0) {
            add(a, b, h, -1.0);
            add(b, a, h, -1.0);
        }
    }
    Eigen::SparseMatrix<double> k(3 * dofCount, 3 * dofCount);
    k.setFromTriplets(trip.begin(), trip.end());
    return k;
}

void ForceModel::linkBlocks(const std::vector<Vec3>& x, const std::vector<std::uint8_t>& broken,
                            std::vector<Eigen::Matrix3d>& blocks, std::vector<DroppedGeometry>* dropped) const
{
    blocks.resize(i_.size());
    if (dropped) dropped->clear();
    for (std::size_t l = 0; l < i_.size(); ++l) {
        if (broken[l]) {
            blocks[l].setZero();
            continue;
        }
        const Vec3 d = x[j_[l]] - x[i_[l]];
        blockOfLink(l, d, d.norm(), blocks[l], dropped);
    }
}

LinkTension ForceModel::blockOfLink(std::size_t l, const Vec3& d, double len, Eigen::Matrix3d& block,
                                    std::vector<DroppedGeometry>* dropped) const
{
    const LinkTension t = tension(l, len);
    linkBlock(d, len, t, true, block);
    if (dropped && t.tension < 0.0) dropped->push_back({static_cast<int>(l), t.tension / len, d / len});
    return t;
}

void ForceModel::forcesAndBlocks(const std::vector<Vec3>& x, const std::vector<std::uint8_t>& broken,
                                 std::vector<Vec3>& f, std::vector<Eigen::Matrix3d>& blocks,
                                 const std::vector<Vec3>& external, std::vector<DroppedGeometry>* dropped) const
{
    checkExternal(external);
    const std::size_t n = nodeCount();
    f.resize(n);
    blocks.resize(i_.size());
    if (dropped) dropped->clear();
    for (std::size_t a = 0; a < n; ++a) f[a] = mesh_->masses[a] * gravity_;
    if (!external.empty())
        for (std::size_t a = 0; a < n; ++a) f[a] += external[a];
    for (std::size_t l = 0; l < i_.size(); ++l) {
        if (broken[l]) {
            blocks[l].setZero();
            continue;
        }
        const Vec3 d = x[j_[l]] - x[i_[l]];
        const double len = d.norm();
        const LinkTension t = blockOfLink(l, d, len, blocks[l], dropped);
        const Vec3 fl = (t.tension / len) * d;
        f[i_[l]] += fl;
        f[j_[l]] -= fl;
    }
}

double ForceModel::gershgorinOmegaMax(const MassSpringState& s) const
{
    // Row r of node a in M^-1/2 K M^-1/2: sum over its links of |H| row sums / sqrt(m m').
    // For a unit u, |u_r| * ||u||_1 <= (1 + sqrt 3) / 2; the geometric term adds g.
    const std::size_t n = nodeCount();
    std::vector<double> row(n, 0.0);
    const double c = 0.5 * (1.0 + std::sqrt(3.0));
    const auto& m = mesh_->masses;
    for (std::size_t l = 0; l < i_.size(); ++l) {
        if (s.broken[l]) continue;
        const int a = i_[l], b = j_[l];
        const double len = (s.positions[b] - s.positions[a]).norm();
        const LinkTension t = tension(l, len);
        const double h = c * t.slope + 2.0 * std::abs(t.tension / len);
        const double cross = h / std::sqrt(m[a] * m[b]);
        row[a] += h / m[a] + cross;
        row[b] += h / m[b] + cross;
    }
    double w2 = 0.0;
    for (std::size_t a = 0; a < n; ++a)
        if (!s.constrained(*mesh_, a)) w2 = std::max(w2, row[a]);
    return std::sqrt(w2);
}

int ForceModel::updateStrainEvents(MassSpringState& s, std::vector<TissueEvent>& events) const
{
    int torn = 0;
    for (std::size_t l = 0; l < i_.size(); ++l) {
        if (s.broken[l]) continue;
        const double strain = (s.positions[j_[l]] - s.positions[i_[l]]).norm() / l0_[l] - 1.0;
        if (strain > failure_[l]) {
            s.broken[l] = 1;
            ++torn;
            events.push_back({TissueEvent::Kind::Tear, static_cast<std::int32_t>(l), strain, 0});
        } else if (strain > damage_[l]) {
            if (!s.overStrained[l]) events.push_back({TissueEvent::Kind::OverStrain, static_cast<std::int32_t>(l), strain, 0});
            s.overStrained[l] = 1;
        } else {
            s.overStrained[l] = 0;
        }
    }
    return torn;
}

int freeDofMap(const MassSpringTemplate& mesh, const MassSpringState& s, std::vector<int>& dof)
{
    dof.assign(mesh.nodeCount(), -1);
    int n = 0;
    for (std::size_t a = 0; a < mesh.nodeCount(); ++a)
        if (!s.constrained(mesh, a)) dof[a] = n++;
    return n;
}

}  // namespace simcore
