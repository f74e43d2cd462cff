#include "common/message_text.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace kitchensim {

std::string QuoteInput(std::string_view text, std::size_t max_chars) {
  return "'" + EscapeInput(text, max_chars) + "'";
}

std::string EscapeInput(std::string_view text, std::size_t max_chars) {
  std::string out;
  std::size_t written = 0;
  for (const char c : text) {
    if (written == max_chars) {
      out += "...";
      break;
    }
    const auto byte = static_cast<unsigned char>(c);
    if (byte >= 0x20 && byte < 0x7f) {
      out += c;
    } else if (c == '\t') {
      out += "\\t";
    } else if (c == '\n') {
      out += "\\n";
    } else {
      char escaped[8];
      std::snprintf(escaped, sizeof(escaped), "\\x%02x", byte);
      out += escaped;
    }
    ++written;
  }
  return out;
}

std::string PrintableMessage(std::string_view text) {
  std::string out;
  for (std::size_t start = 0; start <= text.size();) {
    const std::size_t end = std::min(text.find('\n', start), text.size());
    if (start > 0) out += '\n';
    out += EscapeInput(text.substr(start, end - start), std::string_view::npos);
    start = end + 1;
  }
  return out;
}

std::string FormatNumber(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char text[32];
  if (value == std::floor(value) && std::abs(value) < 1e15) {
    std::snprintf(text, sizeof(text), "%.0f", value);
  } else {
    std::snprintf(text, sizeof(text), "%.6g", value);
  }
  return text;
}

std::string FormatRange(double lo, double hi, std::string_view unit) {
  std::string out = "[" + FormatNumber(lo) + ", " + FormatNumber(hi) + "]";
  if (!unit.empty()) out += " " + std::string(unit);
  return out;
}

}  // namespace kitchensim
