#pragma once
// The one SVG writer of the command-line applications (marops plot, marops run --plot, marops sweep): a document
// built element by element, every attribute value and every text escaped for XML, numbers written in the C++ stream's
// default form, plus the axis helpers the figures use. The figures themselves are in time_plot, box_plot, line_plot
// and polar_plot.
#include <cstddef>
#include <initializer_list>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace marops::app::plot {

// Text with &, <, >, " and ' replaced by their XML entities (safe in element text and in quoted attribute values).
std::string escape_xml(const std::string& text);

// A "nice" step between axis ticks (1, 2 or 5 times a power of ten) for about `count` ticks over span (1 when span is
// not positive).
double tick_step(double span, int count);
// The ticks in [lo, hi]: the multiples of tick_step(hi - lo, count) (at most 4 count + 1 of them, so a range that
// is tiny against its magnitude cannot run away).
std::vector<double> ticks(double lo, double hi, int count);
// A tick label: 4 significant digits, magnitudes below 1e-12 written as 0.
std::string tick_label(double value);
// The colour of series k of a figure (a palette of 8, repeating).
const char* series_colour(std::size_t k);
// A number as the C++ stream writes a double by default (6 significant digits), as in every attribute.
std::string format_number(double value);

// One attribute name='value'; a number is written as the C++ stream writes a double by default (6 significant digits).
struct Attribute {
  Attribute(const char* name, double value);
  Attribute(const char* name, const std::string& value);
  Attribute(const char* name, const char* value);
  const char* name;
  std::string value;  // unescaped
};
using Attributes = std::initializer_list<Attribute>;

class SvgDocument {
 public:
  // An SVG of the given size in pixels, on a white background, font sans-serif 11 px.
  SvgDocument(double width, double height);

  // <tag a='v' .../>
  void element(const char* tag, Attributes attributes);
  // <text x='x' y='y' ...>content</text>
  void text(double x, double y, const std::string& content, Attributes attributes = {});
  // <polyline fill='none' points='x,y x,y ...' .../>
  void polyline(const std::vector<std::pair<double, double>>& points, Attributes attributes);

  // The finished document (closed with </svg>).
  std::string str() const;
  // Writes str() to path; throws marops::Error (io) when it cannot.
  void save(const std::string& path) const;

 private:
  void write_attributes(Attributes attributes);
  void open_tag(const char* tag, Attributes attributes);
  std::ostringstream body_;
};

}  // namespace marops::app::plot
