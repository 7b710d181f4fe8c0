#pragma once
#include <QObject>
#include <QTimer>

#include <chrono>
#include <functional>

namespace ui {

// Watches the whole application for user input (mouse, keys, wheel, touch,
// tablet) and says when none came for `timeout`: the shared-workstation idle
// lock. Only spontaneous events count (what a person did, not what the program
// sends itself); input that reaches the program another way (the instrument
// tracker of a running simulation) is reported through noteActivity().
class IdleMonitor : public QObject {
    Q_OBJECT
public:
    using Clock = std::function<std::chrono::milliseconds()>;

    explicit IdleMonitor(QObject* parent = nullptr);
    ~IdleMonitor() override;

    // 0 = never idle. Restarts the count.
    void setTimeout(std::chrono::milliseconds timeout);
    std::chrono::milliseconds timeout() const { return timeout_; }
    // Tests move time through this; empty: a monotonic clock (the default).
    void setClock(Clock clock);
    // Disarmed after idle() until armed again (the lock screen is up meanwhile).
    void setArmed(bool armed);
    bool armed() const { return armed_; }
    std::chrono::milliseconds idleFor() const { return clock_() - lastActivity_; }

public slots:
    void noteActivity();
    // Emits idle() (once) when armed and the timeout has passed. Runs on a timer;
    // tests with an injected clock call it directly.
    void poll();

signals:
    void idle();

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    void restartTimer();

    Clock clock_;
    std::chrono::milliseconds timeout_{0};
    std::chrono::milliseconds lastActivity_{0};
    bool armed_ = true;
    QTimer timer_;
};

}  // namespace ui
