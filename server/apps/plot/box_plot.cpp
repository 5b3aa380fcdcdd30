#include "plot/box_plot.hpp"

#include <algorithm>
#include <cmath>

#include "plot/svg.hpp"

namespace marops::app::plot {

void write_box_plot(const std::string& svg_path, const std::string& title, const std::string& case_caption,
                    const std::vector<std::string>& case_labels, const std::vector<std::string>& variable_names,
                    const std::vector<std::vector<BoxSummary>>& boxes) {
  const double box_w = 26, gap = 14, left = 80, top = 40, panel_h = 260, bottom = 100;
  const double width = left + case_labels.size() * (box_w + gap) + 40;
  const double height = top + variable_names.size() * (panel_h + bottom);
  SvgDocument svg(width, height);
  svg.text(left, 22, title, {{"font-size", 15.0}});
  for (std::size_t v = 0; v < variable_names.size(); ++v) {
    double lo = 1e300, hi = -1e300;
    for (const auto& c : boxes) {
      if (c.empty()) continue;  // a failed case
      lo = std::min(lo, c[v].min);
      hi = std::max(hi, c[v].max);
    }
    if (!(hi >= lo)) lo = hi = 0;  // every case failed
    if (!(hi > lo)) {
      lo -= 1;
      hi += 1;
    }
    const double y0 = top + v * (panel_h + bottom) + 14;
    auto Y = [&](double x) { return y0 + panel_h - (x - lo) / (hi - lo) * panel_h; };
    svg.text(left, y0 - 4, variable_names[v] + " (whiskers min/max, box p25-p75, line median; cases " + case_caption + ")",
             {{"font-weight", "bold"}});
    svg.element("rect", {{"x", left}, {"y", y0}, {"width", width - left - 20}, {"height", panel_h}, {"fill", "none"}, {"stroke", "#888"}});
    for (double y : ticks(lo, hi, 4)) svg.text(left - 6, Y(y) + 4, tick_label(y), {{"text-anchor", "end"}});
    for (std::size_t c = 0; c < case_labels.size(); ++c) {
      const double x = left + 10 + c * (box_w + gap), xm = x + box_w / 2;
      const std::string label_at =
          "translate(" + format_number(xm - 3) + "," + format_number(y0 + panel_h + 8) + ") rotate(60)";
      if (boxes[c].empty()) {
        svg.text(0, 0, "failed", {{"transform", "translate(" + format_number(xm + 4) + "," + format_number(y0 + panel_h - 6) +
                                                    ") rotate(-90)"},
                                  {"fill", "#c0392b"}});
        svg.text(0, 0, case_labels[c] + " (failed)", {{"transform", label_at}, {"fill", "#c0392b"}});
        continue;
      }
      const BoxSummary& s = boxes[c][v];
      svg.element("line", {{"x1", xm}, {"x2", xm}, {"y1", Y(s.min)}, {"y2", Y(s.max)}, {"stroke", "#444"}});
      svg.element("rect", {{"x", x}, {"y", Y(s.p75)}, {"width", box_w}, {"height", std::max(1.0, Y(s.p25) - Y(s.p75))},
                           {"fill", "#9cc3e6"}, {"stroke", "#1f5fa8"}});
      svg.element("line", {{"x1", x}, {"x2", x + box_w}, {"y1", Y(s.median)}, {"y2", Y(s.median)}, {"stroke", "#c0392b"},
                           {"stroke-width", 2.0}});
      svg.text(0, 0, case_labels[c], {{"transform", label_at}});
    }
  }
  svg.save(svg_path);
}

}  // namespace marops::app::plot
