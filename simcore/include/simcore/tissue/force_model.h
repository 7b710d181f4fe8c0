#pragma once
// Link forces, energies and stiffness of a mass-spring template, evaluated on an
// instance's positions. Precomputes the per-link law parameters so hot loops walk
// flat arrays.
#include <simcore/tissue/mass_spring.h>
#include <simcore/tissue/tissue_events.h>

#include <Eigen/SparseCore>

#include <vector>

namespace simcore {

// Tension T(l) (positive when stretched, uN) and its derivative dT/dl (uN/mm) of one link.
struct LinkTension {
    double tension = 0.0;
    double slope = 0.0;
};

class ForceModel {
public:
    ForceModel(const MassSpringTemplate& mesh, const Vec3& gravity_mm_per_s2);

    const MassSpringTemplate& mesh() const { return *mesh_; }
    const Vec3& gravity() const { return gravity_; }
    std::size_t nodeCount() const { return mesh_->nodeCount(); }
    std::size_t linkCount() const { return i_.size(); }
    int linkNode(std::size_t l, int end) const { return end == 0 ? i_[l] : j_[l]; }
    double restLength(std::size_t l) const { return l0_[l]; }
    double linkK0(std::size_t l) const { return k_[l]; }  // k0 x linkScale, g/s^2
    // Shortest rest length over the links, mm (infinity without links): the solvers'
    // trust radius for one step of a node where the tangent is singular.
    double shortestRestLength() const { return shortest_; }

    // Tension of link l at length len (mm).
    LinkTension tension(std::size_t l, double len) const;

    // f = sum of link forces + m g + external on every node (constrained nodes
    // included, so their entries are the reactions). Broken links are skipped. uN.
    // external: per-node external forces (MassSpringState::externalForces), empty = none;
    // any other size than nodeCount() throws DefinitionError.
    void forces(const std::vector<Vec3>& x, const std::vector<std::uint8_t>& broken, std::vector<Vec3>& f,
                const std::vector<Vec3>& external = {}) const;
    // Elastic energy of the links plus the potential of gravity and of the external
    // forces, -sum (m g + f_ext).x, g·mm^2/s^2 (= 1 nJ). Its gradient is -forces().
    double potentialEnergy(const std::vector<Vec3>& x, const std::vector<std::uint8_t>& broken,
                           const std::vector<Vec3>& external = {}) const;
    double elasticEnergy(const std::vector<Vec3>& x, const std::vector<std::uint8_t>& broken) const;
    double kineticEnergy(const std::vector<Vec3>& v) const;

    // Residual of equation (2) on the free nodes (external forces included): ||sum f||
    // and the force scale ||sum |link force| + |m g| + |f_ext| || it is measured
    // against (relative residual = r / scale).
    struct Residual {
        double norm = 0.0;
        double scale = 0.0;
        double relative() const { return scale > 0.0 ? norm / scale : norm; }
    };
    Residual residual(const MassSpringState& s) const;

    // Stiffness K = -df/dx on the nodes with dof[node] >= 0 (3 consecutive dofs each),
    // lower and upper parts. projectSpd drops the negative geometric term of
    // compressed links so K is positive semi-definite (Newton then always descends).
    Eigen::SparseMatrix<double> stiffness(const std::vector<Vec3>& x, const std::vector<std::uint8_t>& broken,
                                          const std::vector<int>& dof, int dofCount, bool projectSpd) const;
    // What the projection of a compressed link drops: its negative geometric stiffness
    // g = T / l < 0 (uN/mm) across its unit direction u, so that the exact block is
    // H_l + g (I - u u^T).
    struct DroppedGeometry {
        int link = 0;
        double g = 0.0;  // uN/mm, negative
        Vec3 u = Vec3::Zero();
    };
    // Per-link 3x3 stiffness block H_l (K_ii += H, K_ij -= H), projected to PSD. With
    // dropped, the links whose projection changed their block are listed there.
    void linkBlocks(const std::vector<Vec3>& x, const std::vector<std::uint8_t>& broken,
                    std::vector<Eigen::Matrix3d>& blocks, std::vector<DroppedGeometry>* dropped = nullptr) const;

    // forces() and linkBlocks() in one pass over the links (one length, tension and exp per
    // link): bit-identical to calling both.
    void forcesAndBlocks(const std::vector<Vec3>& x, const std::vector<std::uint8_t>& broken, std::vector<Vec3>& f,
                         std::vector<Eigen::Matrix3d>& blocks, const std::vector<Vec3>& external = {},
                         std::vector<DroppedGeometry>* dropped = nullptr) const;

    // Upper bound on the highest angular frequency sqrt(lambda_max(M^-1 K)) at x,
    // from Gershgorin's theorem on M^-1/2 K M^-1/2, rad/s.
    double gershgorinOmegaMax(const MassSpringState& s) const;

    // Tears links beyond their failure strain and flags over-strain crossings;
    // appends the events. Returns the number of links torn.
    int updateStrainEvents(MassSpringState& s, std::vector<TissueEvent>& events) const;

    // Throws DefinitionError("MassSpringState.externalForces", ...) unless external is
    // empty or has one finite entry per node.
    void checkExternal(const std::vector<Vec3>& external) const;

private:
    // Link l's tangent block and, for a compressed link, its dropped geometric
    // term; returns the link's tension (d: the link vector j - i, len its length).
    LinkTension blockOfLink(std::size_t l, const Vec3& d, double len, Eigen::Matrix3d& block,
                            std::vector<DroppedGeometry>* dropped) const;
    const MassSpringTemplate* mesh_;
    Vec3 gravity_;
    std::vector<int> i_, j_;
    std::vector<double> l0_, k_, b_;
    std::vector<double> damage_, failure_;
    double shortest_ = 0.0;
};

// dof[node] = running index for nodes that are neither fixed nor held, else -1.
// Returns the number of free nodes.
int freeDofMap(const MassSpringTemplate& mesh, const MassSpringState& s, std::vector<int>& dof);

}  // namespace simcore
