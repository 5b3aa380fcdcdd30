#include "html_document.hpp"

#include <cstdlib>
#include <fstream>

#include "marops/core/error.hpp"
#include "plot/svg.hpp"

namespace marops::app {

namespace {

bool numeric(const std::string& text) {
  if (text.empty()) return false;
  char* end = nullptr;
  std::strtod(text.c_str(), &end);
  return end == text.c_str() + text.size();
}

constexpr const char* style =
    "body{font-family:sans-serif;margin:1.5em;color:#222}table{border-collapse:collapse;font-size:12px;margin:.5em 0}"
    "th,td{border:1px solid #ccc;padding:2px 6px}th{background:#f0f0f0}td.n{text-align:right}"
    "pre{background:#f7f7f7;border:1px solid #ddd;padding:.6em;font-size:12px;overflow:auto}"
    ".figure{overflow:auto}";

}  // namespace

// The XML escaping of the plot module: its character references (&#39; for the apostrophe) are HTML's too.
std::string escape_html(const std::string& text) { return plot::escape_xml(text); }

std::vector<std::vector<std::string>> parse_csv(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::vector<std::string> row;
  std::string field;
  bool quoted = false, any = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted) {
      if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') field += '"', ++i;
      else if (c == '"') quoted = false;
      else field += c;
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      row.push_back(std::move(field));
      field.clear();
    } else if (c == '\n') {
      row.push_back(std::move(field));
      field.clear();
      rows.push_back(std::move(row));
      row.clear();
      any = false;
      continue;
    } else if (c != '\r') {
      field += c;
    }
    any = true;
  }
  if (any) {
    row.push_back(std::move(field));
    rows.push_back(std::move(row));
  }
  return rows;
}

HtmlDocument::HtmlDocument(const std::string& title) {
  body_ << "<!DOCTYPE html>\n<html lang='en'>\n<head>\n<meta charset='utf-8'>\n<title>" << escape_html(title)
        << "</title>\n<style>" << style << "</style>\n</head>\n<body>\n<h1>" << escape_html(title) << "</h1>\n";
}

void HtmlDocument::heading(const std::string& text) { body_ << "<h2>" << escape_html(text) << "</h2>\n"; }

void HtmlDocument::paragraph(const std::string& text) { body_ << "<p>" << escape_html(text) << "</p>\n"; }

void HtmlDocument::preformatted(const std::string& text) { body_ << "<pre>" << escape_html(text) << "</pre>\n"; }

void HtmlDocument::table(const std::vector<std::vector<std::string>>& rows) {
  body_ << "<div class='figure'>\n<table>\n";
  for (std::size_t r = 0; r < rows.size(); ++r) {
    body_ << "<tr>";
    for (const auto& cell : rows[r]) {
      if (r == 0) body_ << "<th>" << escape_html(cell) << "</th>";
      else body_ << (numeric(cell) ? "<td class='n'>" : "<td>") << escape_html(cell) << "</td>";
    }
    body_ << "</tr>\n";
  }
  body_ << "</table>\n</div>\n";
}

void HtmlDocument::svg(const std::string& svg_text) {
  std::string s = svg_text;
  for (const char* ns : {" xmlns='http://www.w3.org/2000/svg'", " xmlns=\"http://www.w3.org/2000/svg\""}) {
    const auto at = s.find(ns);
    if (at != std::string::npos) s.erase(at, std::string(ns).size());
  }
  body_ << "<div class='figure'>\n" << s << "</div>\n";
}

std::string HtmlDocument::str() const { return body_.str() + "</body>\n</html>\n"; }

void HtmlDocument::save(const std::string& path) const {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw Error(ErrorCategory::io, "cannot write '" + path + "'");
  out << str();
  if (!out) throw Error(ErrorCategory::io, "cannot write '" + path + "'");
}

std::string read_text_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(ErrorCategory::io, "cannot open '" + path + "'");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace marops::app
