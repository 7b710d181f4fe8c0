#pragma once
#include <db/user.h>

#include <QMainWindow>

class QListWidget;
class QLabel;

namespace ui {

class ViewportWidget;

// The shell after sign-in: the lesson list and the microscope view.
class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    explicit MainWindow(const db::User& user, QWidget* parent = nullptr);

    ViewportWidget* viewport() const { return viewport_; }
    // Loads the lesson's scene into the view; false (with the reason shown) when
    // the lesson or its scene cannot be loaded.
    bool openLesson(const QString& lessonId);

private:
    void buildMenus();

    db::User user_;
    QListWidget* lessons_;
    ViewportWidget* viewport_;
    QLabel* lessonTitle_;
};

}  // namespace ui
