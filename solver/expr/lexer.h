#pragma once
// The few lexical rules shared by the expression compiler and the scene reader when they scan an
// expression's text (identifiers and numbers as muparser reads them).
#include <cctype>
#include <string>

namespace gimbal::lexer {

inline bool ident_start(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; }
inline bool ident_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }
inline bool digit(char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; }

// Index just past the number that starts at i (digits and '.', then an optional exponent).
inline size_t skip_number(const std::string& text, size_t i) {
  const size_t n = text.size();
  while (i < n && (digit(text[i]) || text[i] == '.')) ++i;
  if (i < n && (text[i] == 'e' || text[i] == 'E')) {
    size_t k = i + 1;
    if (k < n && (text[k] == '+' || text[k] == '-')) ++k;
    if (k < n && digit(text[k])) {
      i = k;
      while (i < n && digit(text[i])) ++i;
    }
  }
  return i;
}

}  // namespace gimbal::lexer
