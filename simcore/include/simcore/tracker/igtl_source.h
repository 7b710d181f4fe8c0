#pragma once
// OpenIGTLink client source: connects to host:port (PLUS, 3D Slicer, EM tracker
// bridges), takes TRANSFORM, TDATA and QTDATA messages by device name, maps
// device names to instruments, reads the jaw opening from a configurable SENSOR
// device (without one the jaws stay open), and reconnects when the server
// closes the connection. Samples are stamped with the source clock on arrival.
#include <simcore/tracker/tracker_source.h>

#include <atomic>
#include <string>
#include <thread>
#include <vector>

namespace simcore {

struct IgtlDeviceMapping {
    std::string device;        // OpenIGTLink device name (TRANSFORM) or tool name (TDATA/QTDATA element)
    Instrument instrument = Instrument::Left;
};

struct IgtlSourceDef {
    std::string host = "127.0.0.1";
    int port = 18944;                          // OpenIGTLink default port
    std::vector<IgtlDeviceMapping> devices;    // empty: first device seen -> left, second -> right
    std::string jawSensorDevice;               // SENSOR device name giving jaw openings; empty: jaws open
    int jawSensorLeftIndex = 0;                // SENSOR value index for the left jaw
    int jawSensorRightIndex = 1;               // SENSOR value index for the right jaw
    double jawSensorMax = 1.0;                 // sensor value meaning fully open (value / max -> 0..1)
    double reconnectInterval_s = 0.05;         // pause between connection attempts, s
    double receiveTimeout_s = 0.02;            // socket receive timeout, so stop() is prompt, s
};

// Parses "DEVICE=left" / "DEVICE=right" (the --igtl-map argument).
IgtlDeviceMapping parseIgtlMapping(const std::string& arg);  // throws DefinitionError

class IgtlSource final : public TrackerSource {
public:
    explicit IgtlSource(IgtlSourceDef def);
    ~IgtlSource() override;
    void start(SourceClock clock) override;
    void stop() override;

    bool connected() const { return connected_.load(); }
    int connectionCount() const { return connections_.load(); }  // successful connects so far
    long messagesReceived() const { return messages_.load(); }

private:
    void run(std::stop_token st);
    IgtlSourceDef def_;
    SourceClock clock_;
    std::atomic<bool> connected_{false};
    std::atomic<int> connections_{0};
    std::atomic<long> messages_{0};
    std::jthread thread_;
};

}  // namespace simcore
