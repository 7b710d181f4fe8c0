#include "hud_panel.h"

#include <QComboBox>
#include <QGridLayout>
#include <QLabel>

namespace ui {

namespace {
QLabel* makeLabel(const char* name, QWidget* parent)
{
    auto* l = new QLabel(parent);
    l->setObjectName(QString::fromLatin1(name));
    l->setTextFormat(Qt::PlainText);
    return l;
}
}  // namespace

HudPanel::HudPanel(QWidget* parent) : QWidget(parent)
{
    setObjectName(QStringLiteral("hudPanel"));
    step_ = makeLabel("hudStep", this);
    metrics_ = makeLabel("hudMetrics", this);
    display_ = makeLabel("hudDisplayRate", this);
    simulation_ = makeLabel("hudSimulation", this);
    trackers_[0] = makeLabel("hudTracker0", this);
    trackers_[1] = makeLabel("hudTracker1", this);
    message_ = makeLabel("hudMessage", this);
    stereo_ = new QComboBox(this);
    stereo_->setObjectName(QStringLiteral("hudStereoMode"));
    const std::pair<StereoMode, QString> modes[] = {
        {StereoMode::Mono, tr("Mono")},
        {StereoMode::SideBySide, tr("Side by side")},
        {StereoMode::CrossEyed, tr("Cross-eyed")},
        {StereoMode::Anaglyph, tr("Anaglyph red/cyan")},
        {StereoMode::QuadBuffer, tr("Quad-buffer")},
    };
    for (const auto& [mode, text] : modes) stereo_->addItem(text, int(mode));
    connect(stereo_, &QComboBox::activated, this,
            [this](int index) { emit stereoModeRequested(StereoMode(stereo_->itemData(index).toInt())); });

    auto* grid = new QGridLayout(this);
    grid->setContentsMargins(6, 4, 6, 4);
    grid->addWidget(step_, 0, 0, 1, 2);
    grid->addWidget(display_, 0, 2);
    grid->addWidget(trackers_[0], 0, 3);
    grid->addWidget(new QLabel(tr("Stereo:"), this), 0, 4);
    grid->addWidget(stereo_, 0, 5);
    grid->addWidget(metrics_, 1, 0, 1, 2);
    grid->addWidget(simulation_, 1, 2);
    grid->addWidget(trackers_[1], 1, 3);
    grid->addWidget(message_, 1, 4, 1, 2);
    grid->setColumnStretch(1, 1);

    setGuidedStep({});
    setMetrics({});
    setDisplayRate(0, 0);
    setSimulationStopped();
    setTrackerStatus(0, TrackerStatus::MouseKeyboard);
    setTrackerStatus(1, TrackerStatus::MouseKeyboard);
}

void HudPanel::setGuidedStep(const QString& step)
{
    step_->setText(step.isEmpty() ? tr("Free practice") : tr("Step: %1").arg(step));
}

void HudPanel::setMetrics(const QList<QPair<QString, QString>>& nameValue)
{
    QStringList parts;
    for (const auto& [name, value] : nameValue) parts << tr("%1: %2").arg(name, value);
    metrics_->setText(parts.isEmpty() ? tr("No metrics yet") : parts.join(QStringLiteral("   ")));
}

void HudPanel::setDisplayRate(double displayFps, double snapshotFps)
{
    display_->setText(tr("Display: %1 fps (%2 new frames/s)").arg(displayFps, 0, 'f', 0).arg(snapshotFps, 0, 'f', 0));
}

void HudPanel::setSimulationRate(double stepsPerSecond, double lag_ms)
{
    simulation_->setText(tr("Simulation: %1 steps/s, lag %2 ms").arg(stepsPerSecond, 0, 'f', 0).arg(lag_ms, 0, 'f', 1));
}

void HudPanel::setSimulationStopped() { simulation_->setText(tr("Simulation: not running")); }

QString HudPanel::instrumentName(int instrument)
{
    return instrument == 0 ? tr("Forceps") : tr("Needle holder");
}

QString HudPanel::trackerStatusText(TrackerStatus status)
{
    switch (status) {
    case TrackerStatus::MouseKeyboard: return tr("mouse and keyboard");
    case TrackerStatus::Tracking: return tr("tracking");
    case TrackerStatus::Lost: return tr("signal lost");
    case TrackerStatus::None: return tr("not connected");
    }
    return {};
}

void HudPanel::setTrackerStatus(int instrument, TrackerStatus status)
{
    if (instrument < 0 || instrument > 1) return;
    trackers_[instrument]->setText(tr("%1: %2").arg(instrumentName(instrument), trackerStatusText(status)));
}

void HudPanel::setStereoMode(StereoMode mode)
{
    const int i = stereo_->findData(int(mode));
    if (i >= 0) stereo_->setCurrentIndex(i);
}

void HudPanel::setMessage(const QString& message) { message_->setText(message); }

}  // namespace ui
