#include "bench_tissue_plot.h"

#include <QFile>
#include <QTextStream>

#include <algorithm>
#include <cmath>

namespace microsim::bench::tissue {

void writePlot(const QString& path, const std::vector<Curve>& curves, const QString& machine)
{
    const double W = 900, H = 560, left = 80, right = 330, top = 40, bottom = 60;
    const double x0 = -2, x1 = 5, y0 = -5, y1 = 0.5;  // log10 ms, log10 error
    auto px = [&](double ms) { return left + (std::log10(std::max(ms, 1e-2)) - x0) / (x1 - x0) * (W - left - right); };
    auto py = [&](double e) {
        const double l = std::clamp(std::log10(std::max(e, 1e-5)), y0, y1);
        return top + (y1 - l) / (y1 - y0) * (H - top - bottom);
    };
    QFile f(path);
    if (!f.open(QIODevice::WriteOnly | QIODevice::Truncate)) return;
    QTextStream o(&f);
    o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << W << "\" height=\"" << H
      << "\" font-family=\"DejaVu Sans, sans-serif\" font-size=\"12\">\n"
      << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
      << "<text x=\"" << left << "\" y=\"24\" font-size=\"15\">Vessel grab, cold start: max node error / delta vs solver time ("
      << machine.toHtmlEscaped() << ", shared)</text>\n";
    for (int d = int(x0); d <= int(x1); ++d) {
        const double x = px(std::pow(10.0, d));
        o << "<line x1=\"" << x << "\" y1=\"" << top << "\" x2=\"" << x << "\" y2=\"" << H - bottom
          << "\" stroke=\"#ddd\"/>\n<text x=\"" << x << "\" y=\"" << H - bottom + 18 << "\" text-anchor=\"middle\">1e" << d
          << "</text>\n";
    }
    for (int d = int(y0); d <= 0; ++d) {
        const double y = py(std::pow(10.0, d));
        o << "<line x1=\"" << left << "\" y1=\"" << y << "\" x2=\"" << W - right << "\" y2=\"" << y
          << "\" stroke=\"" << (d == -2 ? "#f99" : "#ddd") << "\"/>\n<text x=\"" << left - 8 << "\" y=\"" << y + 4
          << "\" text-anchor=\"end\">1e" << d << "</text>\n";
    }
    for (double budget : {2.0, 10.0, 33.0}) {
        const double x = px(budget);
        o << "<line x1=\"" << x << "\" y1=\"" << top << "\" x2=\"" << x << "\" y2=\"" << H - bottom
          << "\" stroke=\"#9c9\" stroke-dasharray=\"4 3\"/>\n<text x=\"" << x + 3 << "\" y=\"" << top + 12
          << "\" fill=\"#393\">" << budget << " ms</text>\n";
    }
    o << "<rect x=\"" << left << "\" y=\"" << top << "\" width=\"" << W - left - right << "\" height=\"" << H - top - bottom
      << "\" fill=\"none\" stroke=\"black\"/>\n"
      << "<text x=\"" << (left + W - right) / 2 << "\" y=\"" << H - 15 << "\" text-anchor=\"middle\">solver time, ms (log)</text>\n"
      << "<text transform=\"translate(22," << (top + H - bottom) / 2
      << ") rotate(-90)\" text-anchor=\"middle\">max node error / delta (log); red line: 1 %</text>\n";
    const char* colours[] = {"#d62728", "#1f77b4", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b", "#e377c2", "#17becf", "#7f7f7f", "#bcbd22"};
    int i = 0, legend = 0;
    for (const auto& c : curves) {
        if (!c.label.contains(QLatin1String("delta 0.2"))) continue;  // delta = R in the JSON only
        const char* col = colours[i++ % 10];
        o << "<polyline fill=\"none\" stroke=\"" << col << "\" stroke-width=\"1.6\" points=\"";
        for (const auto& p : c.points) o << px(p.first) << "," << py(p.second) << " ";
        o << "\"/>\n";
        const double ly = top + 10 + 18 * legend++;
        o << "<line x1=\"" << W - right + 12 << "\" y1=\"" << ly << "\" x2=\"" << W - right + 36 << "\" y2=\"" << ly
          << "\" stroke=\"" << col << "\" stroke-width=\"2\"/>\n<text x=\"" << W - right + 40 << "\" y=\"" << ly + 4 << "\">"
          << c.label.toHtmlEscaped() << "</text>\n";
    }
    o << "</svg>\n";
}

}  // namespace microsim::bench::tissue
