#pragma once
// The heads-up strip above the viewport (Qt widgets cannot float over a Qt3D
// window container): guided step, live metrics, display and simulation rates,
// tracker status per instrument, and the stereo mode selector.
#include <ui/viewport/stereo_mode.h>

#include <QWidget>

class QComboBox;
class QLabel;

namespace ui {

enum class TrackerStatus { MouseKeyboard, Tracking, Lost, None };

class HudPanel : public QWidget {
    Q_OBJECT
public:
    explicit HudPanel(QWidget* parent = nullptr);

    void setGuidedStep(const QString& step);  // empty: no guided exercise
    void setMetrics(const QList<QPair<QString, QString>>& nameValue);
    // displayFps: all frames; snapshotFps: frames that showed a new snapshot.
    void setDisplayRate(double displayFps, double snapshotFps);
    void setSimulationRate(double stepsPerSecond, double lag_ms);
    void setSimulationStopped();
    void setTrackerStatus(int instrument, TrackerStatus status);
    void setStereoMode(StereoMode mode);
    void setMessage(const QString& message);

    static QString trackerStatusText(TrackerStatus status);
    static QString instrumentName(int instrument);

signals:
    void stereoModeRequested(ui::StereoMode mode);

private:
    QLabel* step_;
    QLabel* metrics_;
    QLabel* display_;
    QLabel* simulation_;
    QLabel* trackers_[2];
    QLabel* message_;
    QComboBox* stereo_;
};

}  // namespace ui
