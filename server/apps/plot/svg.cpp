#include "plot/svg.hpp"

#include <cmath>
#include <fstream>
#include <iomanip>

#include "marops/core/error.hpp"

namespace marops::app::plot {

std::string escape_xml(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;  // a character reference valid in XML and in HTML
      default: out += c;
    }
  }
  return out;
}

double tick_step(double span, int count) {
  if (!(span > 0)) return 1.0;
  const double raw = span / count;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double f = raw / mag;
  return (f < 1.5 ? 1 : f < 3.5 ? 2 : f < 7.5 ? 5 : 10) * mag;
}

std::vector<double> ticks(double lo, double hi, int count) {
  std::vector<double> out;
  const double step = tick_step(hi - lo, count);
  const double first = std::ceil(lo / step) * step;
  for (int k = 0; k <= 4 * count; ++k) {
    const double y = first + k * step;
    if (!(y <= hi + 1e-9 * step)) break;
    out.push_back(y);
  }
  return out;
}

const char* series_colour(std::size_t k) {
  static const char* const colours[] = {"#1f5fa8", "#c0392b", "#27ae60", "#8e44ad", "#d35400", "#16a085", "#7f8c8d", "#2c3e50"};
  return colours[k % (sizeof(colours) / sizeof(colours[0]))];
}

std::string format_number(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

std::string tick_label(double v) {
  std::ostringstream s;
  s << std::setprecision(4) << (std::fabs(v) < 1e-12 ? 0.0 : v);
  return s.str();
}

Attribute::Attribute(const char* n, double v) : name(n), value(format_number(v)) {}
Attribute::Attribute(const char* n, const std::string& v) : name(n), value(v) {}
Attribute::Attribute(const char* n, const char* v) : name(n), value(v) {}

SvgDocument::SvgDocument(double width, double height) {
  body_ << "<svg xmlns='http://www.w3.org/2000/svg' width='" << format_number(width) << "' height='" << format_number(height)
        << "' font-family='sans-serif' font-size='11'>\n";
  element("rect", {{"width", "100%"}, {"height", "100%"}, {"fill", "white"}});
}

void SvgDocument::write_attributes(Attributes attributes) {
  for (const auto& a : attributes) body_ << ' ' << a.name << "='" << escape_xml(a.value) << '\'';
}

void SvgDocument::open_tag(const char* tag, Attributes attributes) {
  body_ << '<' << tag;
  write_attributes(attributes);
}

void SvgDocument::element(const char* tag, Attributes attributes) {
  open_tag(tag, attributes);
  body_ << "/>\n";
}

void SvgDocument::text(double x, double y, const std::string& content, Attributes attributes) {
  body_ << "<text x='" << format_number(x) << "' y='" << format_number(y) << '\'';
  write_attributes(attributes);
  body_ << '>' << escape_xml(content) << "</text>\n";
}

void SvgDocument::polyline(const std::vector<std::pair<double, double>>& points, Attributes attributes) {
  std::string list;
  for (const auto& [x, y] : points) list += format_number(x) + ',' + format_number(y) + ' ';
  open_tag("polyline", attributes);
  body_ << " fill='none' points='" << list << "'/>\n";
}

std::string SvgDocument::str() const { return body_.str() + "</svg>\n"; }

void SvgDocument::save(const std::string& path) const {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw Error(ErrorCategory::io, "cannot write '" + path + "'");
  out << str();
  if (!out) throw Error(ErrorCategory::io, "cannot write '" + path + "'");
}

}  // namespace marops::app::plot
