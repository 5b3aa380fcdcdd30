#pragma once
// The one HTML writer of the command-line applications (report.html of marops sweep and marops operability): a
// self-contained page built block by block, every text escaped, the figures' SVG inlined, the style inlined, no
// scripts and no external reference, so it is viewable offline as one file.
#include <sstream>
#include <string>
#include <vector>

namespace marops::app {

// Text with &, <, >, " and ' replaced by their entities (safe in element text and in quoted attribute values).
std::string escape_html(const std::string& text);

// The rows of a CSV text (fields separated by commas, a quoted field may hold commas and doubled quotes).
std::vector<std::vector<std::string>> parse_csv(const std::string& text);

class HtmlDocument {
 public:
  explicit HtmlDocument(const std::string& title);  // also the page's first heading

  void heading(const std::string& text);
  void paragraph(const std::string& text);
  void preformatted(const std::string& text);
  // A table (scrolling sideways when wide): the first row is the header; a numeric cell is right-aligned.
  void table(const std::vector<std::vector<std::string>>& rows);
  // An SVG document as the plot module writes it, inlined (its XML namespace attribute dropped: HTML knows <svg>).
  void svg(const std::string& svg_text);

  std::string str() const;  // the finished page
  // Writes str() to path; throws marops::Error (io) when it cannot.
  void save(const std::string& path) const;

 private:
  std::ostringstream body_;
};

// The text of a file; throws marops::Error (io) naming it when it cannot be read.
std::string read_text_file(const std::string& path);

}  // namespace marops::app
