#include "viewer_window.h"

#include "help_panel.h"
#include "hud_panel.h"

#include <ui/viewport/viewport_widget.h>

#include <QHBoxLayout>
#include <QVBoxLayout>

namespace ui {

ViewerWindow::ViewerWindow(QWidget* parent) : QWidget(parent)
{
    setObjectName(QStringLiteral("viewerWindow"));
    setWindowTitle(tr("MicroSim viewer"));
    hud_ = new HudPanel(this);
    viewport_ = new ViewportWidget(this);
    help_ = new HelpPanel(this);
    help_->hide();

    auto* middle = new QHBoxLayout;
    middle->setContentsMargins(0, 0, 0, 0);
    middle->addWidget(viewport_, 1);
    middle->addWidget(help_);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(0);
    layout->addWidget(hud_);
    layout->addLayout(middle, 1);

    connect(viewport_, &ViewportWidget::helpToggled, help_, &HelpPanel::toggle);
    connect(hud_, &HudPanel::stereoModeRequested, viewport_, [this](StereoMode m) {
        hud_->setMessage({});
        viewport_->setStereoMode(m);
        hud_->setStereoMode(viewport_->stereoMode());
    });
    connect(viewport_, &ViewportWidget::stereoFallback, hud_, &HudPanel::setMessage);
    hudTimer_.setInterval(500);
    connect(&hudTimer_, &QTimer::timeout, this,
            [this] { hud_->setDisplayRate(viewport_->displayFps(), viewport_->snapshotFps()); });
    hudTimer_.start();
}

}  // namespace ui
