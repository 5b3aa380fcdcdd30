#include "ssp_unit_text.hpp"

#include <cctype>
#include <cmath>
#include <cstddef>
#include <map>

namespace marops::config::ssp {

namespace {

struct Symbol {
  std::array<int, 8> exponents;  // kg m s A K mol cd rad
  double factor;
};

const std::map<std::string, Symbol>& symbols() {
  constexpr double pi = 3.14159265358979323846;
  static const std::map<std::string, Symbol> table = {
      {"kg", {{1, 0, 0, 0, 0, 0, 0, 0}, 1.0}},    {"m", {{0, 1, 0, 0, 0, 0, 0, 0}, 1.0}},
      {"s", {{0, 0, 1, 0, 0, 0, 0, 0}, 1.0}},     {"A", {{0, 0, 0, 1, 0, 0, 0, 0}, 1.0}},
      {"K", {{0, 0, 0, 0, 1, 0, 0, 0}, 1.0}},     {"mol", {{0, 0, 0, 0, 0, 1, 0, 0}, 1.0}},
      {"cd", {{0, 0, 0, 0, 0, 0, 1, 0}, 1.0}},    {"rad", {{0, 0, 0, 0, 0, 0, 0, 1}, 1.0}},
      {"N", {{1, 1, -2, 0, 0, 0, 0, 0}, 1.0}},    {"J", {{1, 2, -2, 0, 0, 0, 0, 0}, 1.0}},
      {"W", {{1, 2, -3, 0, 0, 0, 0, 0}, 1.0}},    {"Pa", {{1, -1, -2, 0, 0, 0, 0, 0}, 1.0}},
      {"Hz", {{0, 0, -1, 0, 0, 0, 0, 0}, 1.0}},   {"V", {{1, 2, -3, -1, 0, 0, 0, 0}, 1.0}},
      {"rpm", {{0, 0, -1, 0, 0, 0, 0, 1}, 2.0 * pi / 60.0}},
      {"deg", {{0, 0, 0, 0, 0, 0, 0, 1}, pi / 180.0}},
  };
  return table;
}

class Parser {
 public:
  explicit Parser(const std::string& text) : text_(text) {}

  bool parse(Unit& out) {
    if (!product(out, 1)) return false;
    return pos_ == text_.size();
  }

 private:
  // factor (('.' | '/') factor)*, each factor raised to sign.
  bool product(Unit& out, int sign) {
    int s = sign;
    for (;;) {
      if (!factor(out, s)) return false;
      if (pos_ < text_.size() && text_[pos_] == '.') {
        s = sign;
      } else if (pos_ < text_.size() && text_[pos_] == '/') {
        s = -sign;
      } else {
        return true;
      }
      ++pos_;
    }
  }

  bool factor(Unit& out, int sign) {
    if (pos_ < text_.size() && text_[pos_] == '(') {
      ++pos_;
      if (!product(out, sign)) return false;
      if (pos_ >= text_.size() || text_[pos_] != ')') return false;
      ++pos_;
      return true;
    }
    if (pos_ < text_.size() && text_[pos_] == '1') {  // "1", "1/s"
      ++pos_;
      return true;
    }
    std::size_t end = pos_;
    while (end < text_.size() && std::isalpha(static_cast<unsigned char>(text_[end]))) ++end;
    const auto it = symbols().find(text_.substr(pos_, end - pos_));
    if (it == symbols().end()) return false;
    pos_ = end;
    int power = 1;
    if (pos_ < text_.size() && (text_[pos_] == '-' || std::isdigit(static_cast<unsigned char>(text_[pos_])))) {
      const bool negative = text_[pos_] == '-';
      if (negative) ++pos_;
      std::size_t digits = pos_;
      while (digits < text_.size() && digits - pos_ < 2 && std::isdigit(static_cast<unsigned char>(text_[digits]))) ++digits;
      if (digits == pos_) return false;
      power = std::stoi(text_.substr(pos_, digits - pos_)) * (negative ? -1 : 1);
      pos_ = digits;
    }
    for (std::size_t i = 0; i < 8; ++i) out.exponents[i] += sign * power * it->second.exponents[i];
    out.factor *= std::pow(it->second.factor, sign * power);
    return true;
  }

  const std::string& text_;
  std::size_t pos_ = 0;
};

}  // namespace

std::optional<Unit> unit_from_text(const std::string& text) {
  if (text.empty()) return std::nullopt;
  Unit u;
  u.name = text;
  if (!Parser(text).parse(u)) return std::nullopt;
  return u;
}

}  // namespace marops::config::ssp
