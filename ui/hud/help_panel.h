#pragma once
// The bindings of mouse and keyboard, beside the viewport (F1 / H toggles it).
#include <QFrame>

namespace ui {

class HelpPanel : public QFrame {
    Q_OBJECT
public:
    explicit HelpPanel(QWidget* parent = nullptr);
public slots:
    void toggle() { setVisible(!isVisible()); }
};

}  // namespace ui
