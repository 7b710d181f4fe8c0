// The OpenIGTLink client against a server written here on libopenigtlink:
// 100 Hz TRANSFORM stream, a SENSOR jaw message, server close, new server.
#include <simcore/definition_error.h>
#include <simcore/runtime/simulation_loop.h>
#include <simcore/tracker/igtl_source.h>

#include <igtlOSUtil.h>
#include <igtlSensorMessage.h>
#include <igtlServerSocket.h>
#include <igtlTransformMessage.h>

#include <QtTest>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <mutex>
#include <thread>

using namespace simcore;

namespace {

int freeLoopbackPort()
{
    const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    a.sin_port = 0;
    ::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a);
    socklen_t len = sizeof a;
    ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len);
    const int port = ntohs(a.sin_port);
    ::close(fd);
    return port;
}

// The server side closes first, so its port sits in TIME_WAIT; a new server on
// the same port needs SO_REUSEADDR, which igtl::ServerSocket does not set.
class ReusableServerSocket : public igtl::ServerSocket {
public:
    using Pointer = igtl::SmartPointer<ReusableServerSocket>;
    static Pointer New()
    {
        Pointer p = new ReusableServerSocket;
        p->UnRegister();
        return p;
    }
    int createReusable(int port)
    {
        m_SocketDescriptor = CreateSocket();
        if (m_SocketDescriptor < 0) return -1;
        const int on = 1;
        ::setsockopt(m_SocketDescriptor, SOL_SOCKET, SO_REUSEADDR, &on, sizeof on);
        if (BindSocket(m_SocketDescriptor, port) != 0 || Listen(m_SocketDescriptor) != 0) {
            CloseSocket();
            return -1;
        }
        return 0;
    }
};

// Streams TRANSFORM "Forceps" at 100 Hz with x = base + 0.1 mm * n until told to
// stop, then closes. Every loop is bounded.
struct TestServer {
    int port;
    double baseX;
    std::atomic<bool> stop{false};
    std::atomic<bool> created{false};
    std::atomic<bool> accepted{false};
    std::atomic<int> sent{0};
    std::mutex m;
    double lastX = 0;
    std::thread thread;

    TestServer(int p, double base) : port(p), baseX(base)
    {
        thread = std::thread([this] { run(); });
    }
    ~TestServer() { close(); }
    void close()
    {
        stop = true;
        if (thread.joinable()) thread.join();
    }
    void run()
    {
        ReusableServerSocket::Pointer server = ReusableServerSocket::New();
        int r = -1;
        for (int i = 0; i < 100 && r < 0 && !stop; ++i) {
            r = server->createReusable(port);
            if (r < 0) igtl::Sleep(20);
        }
        if (r < 0) {
            qWarning("test server: port %d could not be bound", port);
            return;
        }
        created = true;
        igtl::ClientSocket::Pointer socket;
        for (int i = 0; i < 100 && !socket && !stop; ++i) socket = server->WaitForConnection(50);
        if (!socket) {
            server->CloseSocket();
            return;
        }
        accepted = true;
        auto sensor = igtl::SensorMessage::New();
        sensor->SetDeviceName("Jaws");
        sensor->SetLength(2);
        sensor->SetValue(0u, 0.3);
        sensor->SetValue(1u, 0.8);
        sensor->Pack();
        socket->Send(sensor->GetPackPointer(), static_cast<int>(sensor->GetPackSize()));
        for (int n = 0; n < 2000 && !stop; ++n) {  // at most 20 s
            auto msg = igtl::TransformMessage::New();
            msg->SetDeviceName("Forceps");
            igtl::Matrix4x4 mat;
            igtl::IdentityMatrix(mat);
            const double x = baseX + 0.1 * n;
            mat[0][3] = static_cast<float>(x);
            msg->SetMatrix(mat);
            msg->Pack();
            {
                std::lock_guard lock(m);
                lastX = static_cast<double>(static_cast<float>(x));
            }
            socket->Send(msg->GetPackPointer(), static_cast<int>(msg->GetPackSize()));
            ++sent;
            igtl::Sleep(10);
        }
        socket->CloseSocket();
        server->CloseSocket();
    }
    double last()
    {
        std::lock_guard lock(m);
        return lastX;
    }
};

}  // namespace

class TstIgtlSource : public QObject {
    Q_OBJECT
private slots:
    void mappingArguments();
    void followsDropsOutAndReconnects();
};

void TstIgtlSource::mappingArguments()
{
    const IgtlDeviceMapping m = parseIgtlMapping("StylusTip=right");
    QCOMPARE(QString::fromStdString(m.device), QStringLiteral("StylusTip"));
    QCOMPARE(m.instrument, Instrument::Right);
    QCOMPARE(parseIgtlMapping("a=b=left").instrument, Instrument::Left);
    QVERIFY_THROWS_EXCEPTION(DefinitionError, parseIgtlMapping("Stylus"));
    QVERIFY_THROWS_EXCEPTION(DefinitionError, parseIgtlMapping("Stylus=middle"));
}

void TstIgtlSource::followsDropsOutAndReconnects()
{
    const int port = freeLoopbackPort();
    IgtlSourceDef def;
    def.port = port;
    def.devices = {parseIgtlMapping("Forceps=right")};
    def.jawSensorDevice = "Jaws";
    IgtlSource source(def);
    SourceFeed feed({&source});
    StageRunner runner;
    SimulationLoopDef ld;
    ld.duration_s = 4.0;  // OpenIGTLink runs need a duration and follow the wall clock
    ld.input.dropoutTimeout_s = 0.1;
    ld.lagThreshold_s = 10.0;  // a sanitizer build may lag; lag is not what this test checks
    SimulationLoop loop(ld, feed, runner);

    std::mutex m;
    std::size_t consumed = 0, coveredByTheirStep = 0;
    std::vector<double> rightX;
    double lastValidSample = 0, invalidAt = -1;
    loop.setStepHook([&](const StepContext& ctx) {
        std::lock_guard lock(m);
        for (const TrackerSample& s : ctx.samples) {
            ++consumed;
            if (s.time_s > ctx.time_s - ctx.dt_s && s.time_s <= ctx.time_s) ++coveredByTheirStep;
        }
        const InstrumentState& r = ctx.instruments[1];
        if (r.valid) {
            rightX.push_back(r.pose.position_mm.x());
            lastValidSample = r.lastSample_s;
        } else if (r.present && invalidAt < 0) {
            invalidAt = ctx.time_s;
        }
    });

    auto first = std::make_unique<TestServer>(port, 0.0);
    loop.start();
    // Phase 1: stream for a while (bounded wait on progress, not on time).
    for (int i = 0; i < 3000 && first->sent < 50; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    QVERIFY(first->accepted);
    const double x1 = first->last();
    first->close();  // the server goes away
    // Phase 2: a new server on the same port.
    for (int i = 0; i < 3000 && source.connected(); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    QVERIFY(!source.connected());
    TestServer second(port, 100.0);
    for (int i = 0; i < 5000 && second.sent < 20 && loop.simulatedTime() < ld.duration_s - 0.1; ++i)
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
    const double x2 = second.last();
    loop.join();
    second.close();

    QVERIFY(second.created);
    QCOMPARE(source.connectionCount(), 2);
    QVERIFY(second.accepted);
    std::lock_guard lock(m);
    QVERIFY(consumed > 40);
    // Samples are stamped on arrival and consumed by the step that covers the
    // stamp: at most one step between arrival and use (allow a few stragglers
    // emitted just after a step took its samples; they go to the next step).
    QVERIFY2(coveredByTheirStep * 10 >= consumed * 9, qPrintable(QString("%1 of %2").arg(coveredByTheirStep).arg(consumed)));
    // The forceps followed the first stream up to its last pose...
    QVERIFY(std::find(rightX.begin(), rightX.end(), x1) != rightX.end());
    // ... was marked invalid once the server closed, within the dropout timeout
    // of its last sample ...
    QVERIFY(invalidAt > 0);
    QVERIFY2(invalidAt - lastValidSample <= ld.input.dropoutTimeout_s + 2 * ld.dt_s,
             qPrintable(QString("%1 after the last sample").arg(invalidAt - lastValidSample)));
    const auto& ev = loop.events();
    auto drop = std::find_if(ev.begin(), ev.end(), [](const RuntimeEvent& e) { return e.type == RuntimeEvent::Type::TrackerDropout; });
    QVERIFY(drop != ev.end());
    QCOMPARE(drop->instrument, Instrument::Right);
    // ... and followed the second server after reconnecting.
    auto rec = std::find_if(ev.begin(), ev.end(), [](const RuntimeEvent& e) { return e.type == RuntimeEvent::Type::TrackerRecovered; });
    QVERIFY(rec != ev.end());
    QVERIFY(rec->t > drop->t);
    QVERIFY(!rightX.empty() && rightX.back() >= 100.0);
    QVERIFY(std::find(rightX.begin(), rightX.end(), x2) != rightX.end());
    // The SENSOR message set the right jaw (value index 1 = 0.8).
    QCOMPARE(loop.instruments()[1].jaw, 0.8);
    QVERIFY(!loop.instruments()[0].present);  // no device drives the left instrument
}

QTEST_GUILESS_MAIN(TstIgtlSource)
#include "tst_igtl_source.moc"
