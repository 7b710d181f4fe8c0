#pragma once
// Frame read-back shared by the viewport tests.
#include <ui/viewport/viewport_widget.h>

#include <QImage>
#include <QSignalSpy>
#include <QtTest>

namespace test {

// The newest rendered frame: several frames may pass before uploaded buffers
// show, so a few captures are taken and the last one kept.
inline QImage captureFrame(ui::ViewportWidget& w)
{
    QImage last;
    for (int attempt = 0; attempt < 4; ++attempt) {
        QSignalSpy spy(&w, &ui::ViewportWidget::captured);
        w.requestCapture();
        if (!spy.wait(10000)) continue;
        last = spy.takeFirst().at(0).value<QImage>();
        QTest::qWait(30);
    }
    return last;
}

// Keeps the image when MICROSIM_TEST_OUTPUT names a folder.
inline void save(const QImage& img, const QString& name)
{
    if (qEnvironmentVariableIsSet("MICROSIM_TEST_OUTPUT"))
        img.save(qEnvironmentVariable("MICROSIM_TEST_OUTPUT") + QLatin1Char('/') + name);
}

}  // namespace test
