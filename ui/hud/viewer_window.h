#pragma once
// The viewport with its heads-up strip and help panel: the login-free viewing
// mode's window, and the piece a lesson page embeds.
#include <QTimer>
#include <QWidget>

namespace ui {

class HudPanel;
class HelpPanel;
class ViewportWidget;

class ViewerWindow : public QWidget {
    Q_OBJECT
public:
    explicit ViewerWindow(QWidget* parent = nullptr);

    ViewportWidget* viewport() const { return viewport_; }
    HudPanel* hud() const { return hud_; }
    HelpPanel* help() const { return help_; }

private:
    ViewportWidget* viewport_;
    HudPanel* hud_;
    HelpPanel* help_;
    QTimer hudTimer_;
};

}  // namespace ui
