#include <simcore/tracker/sample_processing.h>

#include <simcore/definition_error.h>

#include <cmath>
#include <numbers>

namespace simcore {

void validate(const SampleProcessingDef& def)
{
    if (!(def.motionScale > 0.0))
        throw DefinitionError("SampleProcessingDef.motionScale", "must be positive, got " + std::to_string(def.motionScale));
    if (def.filter.enabled) {
        if (!(def.filter.minCutoff_hz > 0.0))
            throw DefinitionError("SampleProcessingDef.filter.minCutoff_hz", "must be positive");
        if (!(def.filter.derivativeCutoff_hz > 0.0))
            throw DefinitionError("SampleProcessingDef.filter.derivativeCutoff_hz", "must be positive");
        if (def.filter.beta < 0.0) throw DefinitionError("SampleProcessingDef.filter.beta", "must not be negative");
    }
}

double OneEuroFilter::alpha(double cutoff_hz, double dt)
{
    const double tau = 1.0 / (2.0 * std::numbers::pi * cutoff_hz);
    return 1.0 / (1.0 + tau / dt);
}

Vec3 OneEuroFilter::filter(double t, const Vec3& x)
{
    if (!havePos_) {
        havePos_ = true;
        tPos_ = t;
        xPrev_ = x;
        dxPrev_.setZero();
        return x;
    }
    if (!(t > tPos_)) return xPrev_;  // repeated timestamp: nothing to differentiate over
    const double dt = t - tPos_;
    const Vec3 dx = (x - xPrev_) / dt;
    const double ad = alpha(def_.derivativeCutoff_hz, dt);
    dxPrev_ = dxPrev_ + ad * (dx - dxPrev_);
    const double cutoff = def_.minCutoff_hz + def_.beta * dxPrev_.norm();
    const double a = alpha(cutoff, dt);
    xPrev_ = xPrev_ + a * (x - xPrev_);
    tPos_ = t;
    return xPrev_;
}

Quat OneEuroFilter::filter(double t, const Quat& qIn)
{
    Quat q = qIn.normalized();
    if (!haveRot_) {
        haveRot_ = true;
        tRot_ = t;
        qPrev_ = q;
        dqPrev_ = 0;
        return q;
    }
    if (!(t > tRot_)) return qPrev_;
    if (qPrev_.dot(q) < 0) q.coeffs() = -q.coeffs();  // same hemisphere
    const double dt = t - tRot_;
    const double speed = qPrev_.angularDistance(q) / dt;  // rad/s
    dqPrev_ += alpha(def_.derivativeCutoff_hz, dt) * (speed - dqPrev_);
    const double a = alpha(def_.minCutoff_hz + def_.beta * dqPrev_, dt);
    qPrev_ = qPrev_.slerp(a, q).normalized();
    tRot_ = t;
    return qPrev_;
}

SampleProcessor::SampleProcessor(const SampleProcessingDef& def) : def_(def)
{
    validate(def_);
    for (auto& f : filters_) f = OneEuroFilter(def_.filter);
}

TrackerSample SampleProcessor::process(const TrackerSample& raw)
{
    TrackerSample s = raw;
    const Vec3 tipTracker = raw.pose.position_mm + raw.pose.orientation * def_.tipOffset_mm;
    Vec3 p = def_.calibration * tipTracker;
    Quat q = Quat(def_.calibration.rotation()) * raw.pose.orientation;
    p = def_.scaleCenter_mm + def_.motionScale * (p - def_.scaleCenter_mm);
    if (def_.filter.enabled && raw.valid) {
        OneEuroFilter& f = filters_[static_cast<std::size_t>(raw.instrument)];
        p = f.filter(raw.time_s, p);
        q = f.filter(raw.time_s, q);
    }
    s.pose.position_mm = p;
    s.pose.orientation = q.normalized();
    return s;
}

}  // namespace simcore
