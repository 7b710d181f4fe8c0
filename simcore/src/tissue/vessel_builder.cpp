#include <simcore/definition_error.h>
#include <simcore/tissue/vessel_builder.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace simcore {

VesselDef defaultVesselDef() { return VesselDef{}; }

VesselDef vesselPreset(int approxNodes)
{
    VesselDef d;
    // 2 N R = n with R - 1 = L / s and s = 2 pi r_mid / N: 2 N (1 + L N / (2 pi r_mid)) = n.
    const double rMid = d.outerRadius_mm - 0.5 * d.wallThickness_mm;
    const double c = d.length_mm / (2.0 * std::numbers::pi * rMid);
    const double n = std::max(approxNodes, 24);
    const double N = (-1.0 + std::sqrt(1.0 + 2.0 * c * n)) / (2.0 * c);
    d.nodesPerRing = std::max(6, static_cast<int>(std::lround(N)));
    d.rings = std::max(3, static_cast<int>(std::lround(n / (2.0 * d.nodesPerRing))));
    return d;
}

namespace {

void check(const VesselDef& d)
{
    auto need = [](bool ok, const char* field, const std::string& why) {
        if (!ok) throw DefinitionError(std::string("VesselDef.") + field, why);
    };
    need(d.outerRadius_mm > 0, "outerRadius_mm", "must be positive, got " + std::to_string(d.outerRadius_mm));
    const bool sheet = d.shape == VesselShape::Sheet;
    if (sheet) need(d.width_mm > 0, "width_mm", "must be positive, got " + std::to_string(d.width_mm));
    need(d.wallThickness_mm > 0 && (sheet || d.wallThickness_mm < d.outerRadius_mm), "wallThickness_mm",
         "must be in (0, outerRadius_mm = " + std::to_string(d.outerRadius_mm) + "), got "
             + std::to_string(d.wallThickness_mm));
    need(d.length_mm > 0, "length_mm", "must be positive, got " + std::to_string(d.length_mm));
    need(d.rings >= 2, "rings", "must be at least 2, got " + std::to_string(d.rings));
    need(d.nodesPerRing >= 3, "nodesPerRing", "must be at least 3, got " + std::to_string(d.nodesPerRing));
    need(d.density_g_per_mm3 > 0, "density_g_per_mm3", "must be positive");
    need(d.youngsModulus_MPa > 0, "youngsModulus_MPa", "must be positive");
    need(d.axis.norm() > 1e-9, "axis", "must be a non-zero direction");
    need(d.stiffnessGradient > -1.0, "stiffnessGradient", "must be > -1 (stiffness stays positive)");
    need(d.damping_per_s >= 0, "damping_per_s", "must be >= 0");
}

}  // namespace

BuiltVessel buildVessel(const VesselDef& d)
{
    check(d);
    BuiltVessel out;
    auto& m = out.mesh;
    const int R = d.rings, N = d.nodesPerRing;
    out.layout = VesselLayout{R, N};
    // The same numbering as VesselLayout::node. The grid is periodic around a
    // ring: a sheet's rows do not close, so it gets none (its solver falls back
    // to the exact factor).
    if (d.shape == VesselShape::Tube) m.grid = NodeGrid{2, R, N};

    const Vec3 ax = d.axis.normalized();
    // Any vector not parallel to the axis gives the ring's in-plane frame.
    const Vec3 ref = std::abs(ax.z()) < 0.9 ? Vec3::UnitZ() : Vec3::UnitX();
    const Vec3 e1 = (ref - ax * ax.dot(ref)).normalized();
    const Vec3 e2 = ax.cross(e1);
    const bool sheet = d.shape == VesselShape::Sheet;
    const double ro = d.outerRadius_mm, ri = d.outerRadius_mm - d.wallThickness_mm;
    const double h = d.length_mm / (R - 1);
    // A sheet's rows do not close on themselves: no link or face from the last node to the first.
    const int around = sheet ? N - 1 : N;

    const int nodes = 2 * R * N;
    m.restPositions.resize(nodes);
    for (int hull = 0; hull < 2; ++hull)
        for (int r = 0; r < R; ++r)
            for (int k = 0; k < N; ++k) {
                const Vec3 onAxis = d.origin + ax * (h * r);
                if (sheet) {
                    const double across = d.width_mm * (double(k) / (N - 1) - 0.5);
                    const double up = (hull == 0 ? 0.5 : -0.5) * d.wallThickness_mm;
                    m.restPositions[out.layout.node(hull, r, k)] = onAxis + up * e1 + across * e2;
                    continue;
                }
                const double phi = 2.0 * std::numbers::pi * k / N;
                const double rad = hull == 0 ? ro : ri;
                m.restPositions[out.layout.node(hull, r, k)] = onAxis + rad * (std::cos(phi) * e1 + std::sin(phi) * e2);
            }

    // Lumped masses: the wall volume shared equally by the nodes (2 hulls, R rings, N per ring).
    const double volume = (sheet ? d.width_mm * d.wallThickness_mm : std::numbers::pi * (ro * ro - ri * ri)) * d.length_mm;
    const double nodeMass = d.density_g_per_mm3 * volume / nodes;
    m.masses.assign(nodes, nodeMass);
    m.damping.assign(nodes, nodeMass * d.damping_per_s);
    m.fixed.assign(nodes, 0);
    for (int hull = 0; hull < 2; ++hull)
        for (int k = 0; k < N; ++k) {
            if (d.clampStart) m.fixed[out.layout.node(hull, 0, k)] = 1;
            if (d.clampEnd) m.fixed[out.layout.node(hull, R - 1, k)] = 1;
        }
    if (sheet && d.clampSides)
        for (int hull = 0; hull < 2; ++hull)
            for (int r = 0; r < R; ++r) {
                m.fixed[out.layout.node(hull, r, 0)] = 1;
                m.fixed[out.layout.node(hull, r, N - 1)] = 1;
            }

    // Stiffness from Young's modulus (VesselDef::youngsModulus_MPa, 1 MPa for
    // arterial wall at small strain). Along the axis the 2N axial links of a ring gap
    // act in parallel with its 4N in-hull shear diagonals, which add k_s cos^2(theta)
    // each (theta: diagonal to axis); the R-1 gaps act in series. Choosing
    //   k_axial (1 + 2 (k_s / k_axial) <cos^2 theta>) = E A / (2 N h)
    // makes the vessel's axial stiffness E·A/L (checked by tst_tissue_vessel_stiffness).
    // Circumferential and radial links get the same modulus over their own
    // tributary area; shear links a quarter of the axial stiffness.
    const double E = d.youngsModulus_MPa * 1e6;  // N/mm^2 -> g/(mm·s^2)
    const double area = sheet ? d.width_mm * d.wallThickness_mm : std::numbers::pi * (ro * ro - ri * ri);
    const double shearRatio = 0.25;
    double cos2 = 0.0;
    for (double rad : {ro, ri}) {
        const double chord = sheet ? d.width_mm / (N - 1) : 2.0 * rad * std::sin(std::numbers::pi / N);
        cos2 += 0.5 * h * h / (h * h + chord * chord);
    }
    const double kAxial = E * area / (2.0 * N * h) / (1.0 + 2.0 * shearRatio * cos2);
    const double circSpacing = sheet ? d.width_mm / (N - 1) : 2.0 * std::numbers::pi * (0.5 * (ro + ri)) / N;
    const double kCirc = E * (0.5 * d.wallThickness_mm * h) / circSpacing;
    const double kRadial = E * (circSpacing * h) / d.wallThickness_mm;
    const double kShear = shearRatio * kAxial;
    enum Law : std::uint16_t { Circ, Axial, Shear, Radial };
    auto law = [&](double k, const char* name) {
        StiffnessLaw l;
        l.kind = StiffnessLaw::Kind::Exponential;
        l.k0 = k;
        l.stiffening = d.stiffening;
        l.name = name;
        return l;
    };
    m.laws = {law(kCirc, "circumferential"), law(kAxial, "axial"), law(kShear, "shear"), law(kRadial, "radial")};

    auto link = [&](int i, int j, Law l) {
        m.links.push_back({i, j});
        m.restLengths.push_back((m.restPositions[i] - m.restPositions[j]).norm());
        m.linkLaw.push_back(l);
        // Non-homogeneous wall: scale by the link's mean axial position.
        const double ringPos = 0.5 * ((i / N) % R + (j / N) % R) / (R - 1);
        m.linkScale.push_back(1.0 + d.stiffnessGradient * ringPos);
    };
    const auto& L = out.layout;
    for (int hull = 0; hull < 2; ++hull)
        for (int r = 0; r < R; ++r)
            for (int k = 0; k < N; ++k) {
                const int kn = (k + 1) % N;
                const bool closes = k < around;
                if (closes) link(L.node(hull, r, k), L.node(hull, r, kn), Circ);
                if (r + 1 < R) link(L.node(hull, r, k), L.node(hull, r + 1, k), Axial);
                if (r + 1 < R && closes) {
                    link(L.node(hull, r, k), L.node(hull, r + 1, kn), Shear);
                    link(L.node(hull, r, kn), L.node(hull, r + 1, k), Shear);
                }
            }
    for (int r = 0; r < R; ++r)
        for (int k = 0; k < N; ++k) {
            link(L.node(0, r, k), L.node(1, r, k), Radial);
            if (k >= around) continue;
            const int kn = (k + 1) % N;
            link(L.node(0, r, k), L.node(1, r, kn), Shear);   // torsional stability
            link(L.node(0, r, kn), L.node(1, r, k), Shear);
        }

    // Surface triangles, counter-clockwise seen from outside the material.
    auto tri = [&](int a, int b, int c, SurfaceTag t) {
        m.triangles.push_back({a, b, c});
        m.triangleTags.push_back(t);
    };
    for (int r = 0; r + 1 < R; ++r)
        for (int k = 0; k < around; ++k) {
            const int kn = (k + 1) % N;
            // outer wall: normal points away from the axis
            tri(L.node(0, r, k), L.node(0, r, kn), L.node(0, r + 1, kn), SurfaceTag::Outer);
            tri(L.node(0, r, k), L.node(0, r + 1, kn), L.node(0, r + 1, k), SurfaceTag::Outer);
            // lumen: normal points towards the axis
            tri(L.node(1, r, k), L.node(1, r + 1, kn), L.node(1, r, kn), SurfaceTag::Lumen);
            tri(L.node(1, r, k), L.node(1, r + 1, k), L.node(1, r + 1, kn), SurfaceTag::Lumen);
        }
    for (int k = 0; k < around; ++k) {
        const int kn = (k + 1) % N;
        // end annuli: start faces -axis, end faces +axis
        tri(L.node(0, 0, k), L.node(1, 0, k), L.node(1, 0, kn), d.clampStart ? SurfaceTag::ClampedEnd : SurfaceTag::CutEnd);
        tri(L.node(0, 0, k), L.node(1, 0, kn), L.node(0, 0, kn), d.clampStart ? SurfaceTag::ClampedEnd : SurfaceTag::CutEnd);
        tri(L.node(0, R - 1, k), L.node(0, R - 1, kn), L.node(1, R - 1, kn), d.clampEnd ? SurfaceTag::ClampedEnd : SurfaceTag::CutEnd);
        tri(L.node(0, R - 1, k), L.node(1, R - 1, kn), L.node(1, R - 1, k), d.clampEnd ? SurfaceTag::ClampedEnd : SurfaceTag::CutEnd);
    }

    if (sheet) {
        // The sheet's two side edges, facing -e2 (k = 0) and +e2 (k = N - 1).
        const SurfaceTag side = d.clampSides ? SurfaceTag::ClampedEnd : SurfaceTag::CutEnd;
        for (int r = 0; r + 1 < R; ++r) {
            tri(L.node(0, r, 0), L.node(0, r + 1, 0), L.node(1, r + 1, 0), side);
            tri(L.node(0, r, 0), L.node(1, r + 1, 0), L.node(1, r, 0), side);
            tri(L.node(0, r, N - 1), L.node(1, r + 1, N - 1), L.node(0, r + 1, N - 1), side);
            tri(L.node(0, r, N - 1), L.node(1, r, N - 1), L.node(1, r + 1, N - 1), side);
        }
    }
    validate(m);
    return out;
}

}  // namespace simcore
