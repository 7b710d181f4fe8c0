#pragma once
// Shared by the tests that tie knots by scripted hand motion (tst_knot_motion,
// tst_knot_hand_tie): the stitch they tie over, their tuning knobs, the needle's
// turn, and whether a knot is where it lies rather than made by how the thread is
// closed far off.
#include <simcore/math/vec.h>
#include <simcore/suture/knot.h>
#include <simcore/suture/suture.h>

#include <cstdlib>
#include <map>
#include <string>
#include <vector>

namespace simcore::test {

using Knobs = std::map<std::string, double>;

// `set` overrides the defaults: "key=value,key=value" (exploration runs).
inline Knobs withKnobs(Knobs p, const char* set)
{
    if (!set) return p;
    const std::string s(set);
    for (std::size_t pos = 0; pos < s.size();) {
        std::size_t c = s.find(',', pos);
        if (c == std::string::npos) c = s.size();
        const std::string item = s.substr(pos, c - pos);
        const std::size_t eq = item.find('=');
        if (eq != std::string::npos) p[item.substr(0, eq)] = std::atof(item.substr(eq + 1).c_str());
        pos = c + 1;
    }
    return p;
}

// Direction a turned a fraction f of the way to b on the great circle; reversed, by
// way of the vertical (a linear blend would flip a held needle through the knot in
// one step).
inline Vec3 turnAtRate(const Vec3& a, const Vec3& b, double f)
{
    if (a.dot(b) < -0.99) {
        const Vec3 mid = (Vec3::UnitZ() - Vec3::UnitZ().dot(a) * a).normalized();
        return f < 0.5 ? turnAtRate(a, mid, 2 * f) : turnAtRate(mid, b, 2 * f - 1);
    }
    return (Quat::Identity().slerp(f, Quat::FromTwoVectors(a, b)) * a).normalized();
}

// Of the 676 closures of `core` with each end continued 50 mm along each of 26
// directions, those whose determinant is det: all of them for a knot that lies
// where it is, whatever the ends do far off.
inline int closuresOfDeterminant(const std::vector<Vec3>& core, long long det)
{
    std::vector<Vec3> dirs;
    for (int a = -1; a <= 1; ++a)
        for (int b = -1; b <= 1; ++b)
            for (int c = -1; c <= 1; ++c)
                if (a || b || c) dirs.push_back(Vec3(a, b, c).normalized());
    int n = 0;
    for (const Vec3& da : dirs)
        for (const Vec3& db : dirs) {
            std::vector<Vec3> c = core;
            c.insert(c.begin(), core.front() + 50.0 * da);
            c.push_back(core.back() + 50.0 * db);
            n += knotDeterminant(c, Vec3(0.31, 0.17, 0.93)) == det;
        }
    return n;
}

// The throws of a recognition as the tests print and compare them: " +1 -2" is a
// right-handed single then a left-handed double, from the stitch up.
inline std::string throwHands(const KnotResult& k)
{
    std::string hands;
    for (const auto& th : k.throwList) hands += std::string(th.handedness > 0 ? " +" : " -") + (th.isDouble ? "2" : "1");
    return hands;
}

// A thread through two holes 2a apart at (+-a, 0, 0) in a floor (z = 0): the long
// strand (the needle's end) lies along +x from the hole at +a, the stitch takes what
// the two strands leave as a U under the floor, pinned node by node as tissue holds
// it, and the short strand lies along -x from the hole at -a. needleSideY: the side
// (+-1 along y) the needle curves to.
struct PinnedStitch {
    Suture suture;
    int first = 0;                     // the swage node (the needle's edges come before it)
    int holeLong = 0, holeShort = 0;   // the nodes at the holes (pinned, and all between)
    int end = 0;                       // the short end's last node
    std::vector<double> arc;           // mm, of each node from the needle's tip
    std::vector<Vec3> laid;            // where the nodes were laid
};

inline PinnedStitch pinnedStitch(const SutureDef& def, double a, double longLen, double shortLen, double needleSideY = 1.0)
{
    const double r = 0.5 * def.diameter_mm;
    const double depth = 0.5 * (def.length_mm - longLen - shortLen - 2 * a);
    PinnedStitch st{Suture(def, Vec3(a + longLen, 0, r), Vec3(-1, 0, 0), Vec3(0, needleSideY, 0)), 0, 0, 0, 0, {}, {}};
    Suture& s = st.suture;
    st.first = s.needleEdgeCount(0);
    const std::vector<Vec3> path{Vec3(a, 0, r), Vec3(a, 0, -depth), Vec3(-a, 0, -depth), Vec3(-a, 0, r), Vec3(-a - 0.1, 0, r)};
    s.setPositions(0, threadAlongPath(s.positions(0), s.restLengths(0), st.first, path));
    st.laid = s.positions(0);
    st.arc = {0.0};
    for (double l : s.restLengths(0)) st.arc.push_back(st.arc.back() + l);
    auto nearest = [&](const Vec3& q) {
        int b = st.first;
        for (int i = st.first; i < int(st.laid.size()); ++i)
            if ((st.laid[i] - q).norm() < (st.laid[b] - q).norm()) b = i;
        return b;
    };
    st.holeLong = nearest(Vec3(a, 0, 0));
    st.holeShort = nearest(Vec3(-a, 0, 0));
    for (int i = st.holeLong; i <= st.holeShort; ++i) s.grasp(0, st.arc[i], st.laid[i]);
    s.addPlane({Vec3(0, 0, 0), Vec3::UnitZ()});
    st.end = int(st.laid.size()) - 1;
    return st;
}

}  // namespace simcore::test
