#pragma once
// Hand-written SVG: log-log plot of error (fraction of delta) against solver time.
#include <QString>

#include <utility>
#include <vector>

namespace microsim::bench::tissue {

struct Curve {
    QString label;
    std::vector<std::pair<double, double>> points;  // (time ms, error / delta)
};

void writePlot(const QString& path, const std::vector<Curve>& curves, const QString& machine);

}  // namespace microsim::bench::tissue
