#include "idle_monitor.h"

#include <QCoreApplication>
#include <QEvent>

#include <algorithm>

namespace ui {

namespace {
bool isUserInput(QEvent::Type t)
{
    switch (t) {
    case QEvent::MouseButtonPress:
    case QEvent::MouseButtonRelease:
    case QEvent::MouseButtonDblClick:
    case QEvent::MouseMove:
    case QEvent::Wheel:
    case QEvent::KeyPress:
    case QEvent::KeyRelease:
    case QEvent::TouchBegin:
    case QEvent::TouchUpdate:
    case QEvent::TouchEnd:
    case QEvent::TabletPress:
    case QEvent::TabletMove:
    case QEvent::TabletRelease:
        return true;
    default:
        return false;
    }
}

std::chrono::milliseconds steadyNow()
{
    return std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::steady_clock::now().time_since_epoch());
}
}  // namespace

IdleMonitor::IdleMonitor(QObject* parent) : QObject(parent), clock_(&steadyNow)
{
    lastActivity_ = clock_();
    connect(&timer_, &QTimer::timeout, this, &IdleMonitor::poll);
    if (QCoreApplication::instance()) QCoreApplication::instance()->installEventFilter(this);
}

IdleMonitor::~IdleMonitor()
{
    if (QCoreApplication::instance()) QCoreApplication::instance()->removeEventFilter(this);
}

void IdleMonitor::setTimeout(std::chrono::milliseconds timeout)
{
    timeout_ = std::max(timeout, std::chrono::milliseconds(0));
    noteActivity();
    restartTimer();
}

void IdleMonitor::setClock(Clock clock)
{
    clock_ = clock ? std::move(clock) : Clock(&steadyNow);
    noteActivity();
}

void IdleMonitor::setArmed(bool armed)
{
    armed_ = armed;
    noteActivity();
    restartTimer();
}

void IdleMonitor::noteActivity() { lastActivity_ = clock_(); }

void IdleMonitor::poll()
{
    if (!armed_ || timeout_.count() == 0) return;
    if (clock_() - lastActivity_ < timeout_) return;
    armed_ = false;
    timer_.stop();
    emit idle();
}

void IdleMonitor::restartTimer()
{
    timer_.stop();
    if (!armed_ || timeout_.count() == 0) return;
    // A tenth of the timeout, 20 ms to 1 s: the lock comes at most a second late
    // and the check costs nothing.
    timer_.start(std::clamp(timeout_ / 10, std::chrono::milliseconds(20), std::chrono::milliseconds(1000)));
}

bool IdleMonitor::eventFilter(QObject* watched, QEvent* event)
{
    if (event->spontaneous() && isUserInput(event->type())) lastActivity_ = clock_();
    return QObject::eventFilter(watched, event);
}

}  // namespace ui
