#include <simcore/tracker/igtl_source.h>

#include <simcore/definition_error.h>

#include <igtlClientSocket.h>
#include <igtlMessageHeader.h>
#include <igtlQuaternionTrackingDataMessage.h>
#include <igtlSensorMessage.h>
#include <igtlTrackingDataMessage.h>
#include <igtlTransformMessage.h>

#include <Eigen/SVD>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstring>
#include <map>

namespace simcore {

IgtlDeviceMapping parseIgtlMapping(const std::string& arg)
{
    const auto eq = arg.rfind('=');
    if (eq == std::string::npos || eq == 0)
        throw DefinitionError("igtl-map", "expected DEVICE=left|right, got '" + arg + "'");
    const std::string side = arg.substr(eq + 1);
    IgtlDeviceMapping m;
    m.device = arg.substr(0, eq);
    if (side == "left") m.instrument = Instrument::Left;
    else if (side == "right") m.instrument = Instrument::Right;
    else throw DefinitionError("igtl-map", "instrument must be left or right, got '" + side + "'");
    return m;
}

IgtlSource::IgtlSource(IgtlSourceDef def) : def_(std::move(def))
{
    if (def_.port <= 0 || def_.port > 65535) throw DefinitionError("IgtlSourceDef.port", "must be in 1..65535");
    if (!(def_.reconnectInterval_s > 0)) throw DefinitionError("IgtlSourceDef.reconnectInterval_s", "must be positive");
    if (!(def_.receiveTimeout_s > 0)) throw DefinitionError("IgtlSourceDef.receiveTimeout_s", "must be positive");
    if (!(def_.jawSensorMax > 0)) throw DefinitionError("IgtlSourceDef.jawSensorMax", "must be positive");
}

IgtlSource::~IgtlSource() { stop(); }

void IgtlSource::start(SourceClock clock)
{
    clearStopped();
    clock_ = std::move(clock);
    thread_ = std::jthread([this](std::stop_token st) { run(st); });
}

void IgtlSource::stop()
{
    if (thread_.joinable()) {
        thread_.request_stop();
        thread_.join();
    }
    markStopped();
}

namespace {

// Reads exactly len bytes. With a receive timeout set, igtl::Socket::Receive
// may return a part; keep reading. Returns 1 when complete, -1 when nothing
// arrived before the timeout, 0 when the connection closed or broke.
int readExact(igtl::ClientSocket* socket, void* data, int len, const std::stop_token& st)
{
    char* p = static_cast<char*>(data);
    int left = len;
    // Bounded: a peer that stops mid-message for ~4 s counts as gone.
    for (int tries = 0; left > 0 && tries < 200 && !st.stop_requested(); ++tries) {
        const int got = socket->Receive(p, left, 0);
        if (got == 0) return 0;
        if (got < 0) {
            if (left == len) return -1;
            continue;
        }
        p += got;
        left -= got;
    }
    return left == 0 ? 1 : 0;
}

Pose poseFromMatrix(const igtl::Matrix4x4& m)
{
    Eigen::Matrix3d r;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) r(i, j) = m[i][j];
    Pose p;
    p.position_mm = Vec3(m[0][3], m[1][3], m[2][3]);
    // Trackers send slightly non-orthonormal matrices; take the nearest rotation.
    Eigen::JacobiSVD<Eigen::Matrix3d> svd(r, Eigen::ComputeFullU | Eigen::ComputeFullV);
    Eigen::Matrix3d rot = svd.matrixU() * svd.matrixV().transpose();
    if (rot.determinant() < 0) rot = Eigen::Matrix3d::Identity();
    p.orientation = Quat(rot).normalized();
    return p;
}

}  // namespace

void IgtlSource::run(std::stop_token st)
{
    std::map<std::string, Instrument> map;
    for (const auto& d : def_.devices) map[d.device] = d.instrument;
    const bool autoMap = map.empty();
    std::array<double, kInstrumentCount> jaw{1.0, 1.0};
    std::array<Pose, kInstrumentCount> lastPose{};
    std::array<bool, kInstrumentCount> seen{false, false};
    const int timeoutMs = std::max(1, static_cast<int>(def_.receiveTimeout_s * 1000.0));

    auto instrumentFor = [&](const std::string& name, Instrument& out) {
        auto it = map.find(name);
        if (it == map.end()) {
            if (!autoMap || map.size() >= static_cast<std::size_t>(kInstrumentCount)) return false;
            it = map.emplace(name, static_cast<Instrument>(map.size())).first;
        }
        out = it->second;
        return true;
    };
    auto emitPose = [&](Instrument ins, const Pose& p) {
        const auto k = static_cast<std::size_t>(ins);
        lastPose[k] = p;
        seen[k] = true;
        TrackerSample s;
        s.time_s = clock_();
        s.instrument = ins;
        s.pose = p;
        s.jaw = jaw[k];
        publishSample(s);
        advanceHorizon(s.time_s);
    };

    while (!st.stop_requested()) {
        igtl::ClientSocket::Pointer socket = igtl::ClientSocket::New();
        if (socket->ConnectToServer(def_.host.c_str(), def_.port) != 0) {
            advanceHorizon(clock_());
            std::this_thread::sleep_for(std::chrono::duration<double>(def_.reconnectInterval_s));
            continue;
        }
        socket->SetReceiveTimeout(timeoutMs);
        connected_ = true;
        ++connections_;
        igtl::MessageHeader::Pointer header = igtl::MessageHeader::New();
        while (!st.stop_requested()) {
            header->InitPack();
            const int r = readExact(socket, header->GetPackPointer(), header->GetPackSize(), st);
            if (r == -1) {  // timeout: nothing arrived, the connection is still up
                advanceHorizon(clock_());
                continue;
            }
            if (r == 0) break;  // closed or broken
            header->Unpack();
            ++messages_;
            const char* type = header->GetDeviceType();
            const std::string device = header->GetDeviceName();
            bool broken = false;
            auto receiveBody = [&](igtl::MessageBase* msg) {
                msg->SetMessageHeader(header);
                msg->AllocatePack();
                if (readExact(socket, msg->GetPackBodyPointer(), static_cast<int>(msg->GetPackBodySize()), st) != 1) {
                    broken = true;
                    return false;
                }
                return (msg->Unpack(1) & igtl::MessageHeader::UNPACK_BODY) != 0;
            };
            bool ok = true;
            if (std::strcmp(type, "TRANSFORM") == 0) {
                auto msg = igtl::TransformMessage::New();
                ok = receiveBody(msg);
                Instrument ins{};
                if (ok && instrumentFor(device, ins)) {
                    igtl::Matrix4x4 m;
                    msg->GetMatrix(m);
                    emitPose(ins, poseFromMatrix(m));
                }
            } else if (std::strcmp(type, "TDATA") == 0) {
                auto msg = igtl::TrackingDataMessage::New();
                ok = receiveBody(msg);
                for (int e = 0; ok && e < msg->GetNumberOfTrackingDataElements(); ++e) {
                    igtl::TrackingDataElement::Pointer el;
                    msg->GetTrackingDataElement(e, el);
                    Instrument ins{};
                    if (!instrumentFor(el->GetName(), ins)) continue;
                    igtl::Matrix4x4 m;
                    el->GetMatrix(m);
                    emitPose(ins, poseFromMatrix(m));
                }
            } else if (std::strcmp(type, "QTDATA") == 0) {
                auto msg = igtl::QuaternionTrackingDataMessage::New();
                ok = receiveBody(msg);
                for (int e = 0; ok && e < msg->GetNumberOfQuaternionTrackingDataElements(); ++e) {
                    igtl::QuaternionTrackingDataElement::Pointer el;
                    msg->GetQuaternionTrackingDataElement(e, el);
                    Instrument ins{};
                    if (!instrumentFor(el->GetName(), ins)) continue;
                    float pos[3], q[4];
                    el->GetPosition(pos);
                    el->GetQuaternion(q);  // x, y, z, w
                    Pose p;
                    p.position_mm = Vec3(pos[0], pos[1], pos[2]);
                    p.orientation = Quat(q[3], q[0], q[1], q[2]).normalized();
                    emitPose(ins, p);
                }
            } else if (std::strcmp(type, "SENSOR") == 0 && !def_.jawSensorDevice.empty() && device == def_.jawSensorDevice) {
                auto msg = igtl::SensorMessage::New();
                ok = receiveBody(msg);
                if (ok) {
                    const unsigned n = msg->GetLength();
                    const int idx[kInstrumentCount] = {def_.jawSensorLeftIndex, def_.jawSensorRightIndex};
                    for (int i = 0; i < kInstrumentCount; ++i)
                        if (idx[i] >= 0 && static_cast<unsigned>(idx[i]) < n)
                            jaw[static_cast<std::size_t>(i)] =
                                std::clamp(msg->GetValue(static_cast<unsigned>(idx[i])) / def_.jawSensorMax, 0.0, 1.0);
                }
            } else {
                std::vector<char> skip(static_cast<std::size_t>(header->GetBodySizeToRead()));
                broken = !skip.empty() && readExact(socket, skip.data(), static_cast<int>(skip.size()), st) != 1;
            }
            (void)ok;  // a message failing its CRC is dropped, the stream goes on
            if (broken) break;
        }
        socket->CloseSocket();
        connected_ = false;
        // The server went away: the instruments it drove are lost until it returns.
        for (int i = 0; i < kInstrumentCount; ++i) {
            if (!seen[static_cast<std::size_t>(i)]) continue;
            TrackerSample s;
            s.time_s = clock_();
            s.instrument = static_cast<Instrument>(i);
            s.pose = lastPose[static_cast<std::size_t>(i)];
            s.jaw = jaw[static_cast<std::size_t>(i)];
            s.valid = false;
            publishSample(s);
            advanceHorizon(s.time_s);
        }
        if (!st.stop_requested()) std::this_thread::sleep_for(std::chrono::duration<double>(def_.reconnectInterval_s));
    }
    markStopped();
}

}  // namespace simcore
