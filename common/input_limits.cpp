#include "common/input_limits.h"

#include <algorithm>
#include <fstream>
#include <sstream>
#include <vector>

#include "common/input_error.h"
#include "common/message_text.h"

namespace kitchensim {
namespace {

std::string Size(std::size_t bytes) {
  if (bytes < (1u << 20)) return FormatNumber(static_cast<double>(bytes) / 1024.0) + " KiB";
  return FormatNumber(static_cast<double>(bytes) / (1u << 20)) + " MiB";
}

[[noreturn]] void TooLarge(const std::string& file, std::size_t bytes, std::size_t max_bytes,
                           std::string_view what) {
  throw InputError(file, 0, "size",
                   "the file holds " + Size(bytes) + "; a " + std::string(what) +
                       " file may hold at most " + Size(max_bytes));
}

[[noreturn]] void TooDeep(const std::string& file, int line, int max_depth) {
  throw InputError(file, line, "nesting",
                   "more than " + std::to_string(max_depth) +
                       " levels of nesting: no kitchensim input needs so many, and the parser "
                       "would run out of stack");
}

// YAML's scanner state across lines: an open quoted scalar, flow depth, block scalar.
struct YamlScan {
  std::vector<int> block_indents;  // indentation of the open block collections
  int flow_depth = 0;
  char quote = 0;                // '\'' or '"' while a quoted scalar spans lines
  int block_scalar_indent = -1;  // >= 0: inside a | or > scalar whose parent is at this indent
};

bool StartsValue(char previous) {
  return previous == 0 || previous == ':' || previous == '-' || previous == '[' ||
         previous == '{' || previous == ',' || previous == '?';
}

}  // namespace

std::string ReadInputFile(const std::filesystem::path& path, std::size_t max_bytes,
                          std::string_view what) {
  const std::string file = path.string();
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (!std::filesystem::exists(status)) {
    throw InputError(file, 0, "", std::string(what) + " file not found");
  }
  if (std::filesystem::is_directory(status)) {
    throw InputError(file, 0, "", "expected a " + std::string(what) + " file, found a folder");
  }
  std::size_t expected = 0;
  if (std::filesystem::is_regular_file(status)) {
    const std::uintmax_t bytes = std::filesystem::file_size(path, ec);
    if (!ec && bytes > max_bytes) TooLarge(file, static_cast<std::size_t>(bytes), max_bytes, what);
    if (!ec) expected = static_cast<std::size_t>(bytes);
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(file, 0, "", "cannot read the " + std::string(what) + " file");
  // a pipe or device has no size up front (and a file may grow): read in pieces, at most one
  // byte past the limit
  std::string text;
  text.reserve(expected);
  char buffer[1 << 16];
  while (in && text.size() <= max_bytes) {
    in.read(buffer, sizeof(buffer));
    text.append(buffer, static_cast<std::size_t>(in.gcount()));
  }
  if (text.size() > max_bytes) TooLarge(file, text.size(), max_bytes, what);
  return text;
}

void CheckInputSize(std::string_view text, const std::string& file, std::size_t max_bytes,
                    std::string_view what) {
  if (text.size() > max_bytes) TooLarge(file, text.size(), max_bytes, what);
}

void CheckNoNulByte(std::string_view text, const std::string& file, std::string_view what) {
  const std::size_t nul = text.find('\0');
  if (nul == std::string_view::npos) return;
  const auto line = 1 + std::count(text.begin(), text.begin() + nul, '\n');
  throw InputError(file, static_cast<int>(line), "",
                   "a NUL byte: a " + std::string(what) + " file of this kind is text");
}

void CheckYamlNesting(std::string_view text, const std::string& file, int max_depth) {
  YamlScan s;
  int line_number = 0;
  std::size_t start = 0;
  while (start <= text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    const std::string_view line = text.substr(start, end - start);
    start = end + 1;
    ++line_number;

    std::size_t i = 0;
    while (i < line.size() && line[i] == ' ') ++i;
    const int indent = static_cast<int>(i);
    const bool blank = i == line.size() || line[i] == '#' || line[i] == '\r';
    if (s.block_scalar_indent >= 0) {
      if (blank || indent > s.block_scalar_indent) continue;
      s.block_scalar_indent = -1;
    }
    if (blank && s.quote == 0) continue;
    if (s.quote == 0 && s.flow_depth == 0) {
      if (line.substr(i, 3) == "---" || line.substr(i, 3) == "...") {
        s.block_indents.clear();
        continue;
      }
      while (!s.block_indents.empty() && s.block_indents.back() > indent) {
        s.block_indents.pop_back();
      }
      if (s.block_indents.empty() || s.block_indents.back() < indent) {
        s.block_indents.push_back(indent);
      }
    }
    int compact = 0;  // "- - - x": each dash opens a sequence inside the last
    int deepest_flow = s.flow_depth;
    char previous = 0;
    char last = 0;  // the last character outside quotes and comments
    for (; i < line.size(); ++i) {
      const char c = line[i];
      if (s.quote == '"') {
        if (c == '\\') {
          ++i;
        } else if (c == '"') {
          s.quote = 0;
        }
        continue;
      }
      if (s.quote == '\'') {
        if (c == '\'' && i + 1 < line.size() && line[i + 1] == '\'') {
          ++i;
        } else if (c == '\'') {
          s.quote = 0;
        }
        continue;
      }
      if (c == ' ' || c == '\t' || c == '\r') continue;
      if (c == '#' && (i == 0 || line[i - 1] == ' ' || line[i - 1] == '\t')) break;
      if ((c == '\'' || c == '"') && StartsValue(previous)) {
        s.quote = c;
      } else if (c == '[' || c == '{') {
        deepest_flow = std::max(deepest_flow, ++s.flow_depth);
      } else if ((c == ']' || c == '}') && s.flow_depth > 0) {
        --s.flow_depth;
      } else if ((c == '-' || c == '?') && StartsValue(previous) && s.flow_depth == 0 &&
                 (i + 1 == line.size() || line[i + 1] == ' ')) {
        ++compact;
      }
      previous = c;
      last = c;
    }
    const int depth = static_cast<int>(s.block_indents.size()) + compact + deepest_flow;
    if (depth > max_depth) TooDeep(file, line_number, max_depth);
    // a block scalar indicator ("key: |", "- >-") ends its line; its content is text
    if (s.quote == 0 && s.flow_depth == 0 &&
        (last == '|' || last == '>' || last == '-' || last == '+' ||
         (last >= '1' && last <= '9'))) {
      const std::size_t bar = line.find_last_of("|>");
      if (bar != std::string_view::npos) {
        const std::string_view tail = line.substr(bar + 1);
        const bool indicator = tail.find_first_not_of("+-0123456789 \r") == std::string_view::npos;
        const char before = bar == 0 ? ' ' : line[bar - 1];
        if (indicator && (before == ' ' || before == ':' || before == '-')) {
          s.block_scalar_indent = indent;
        }
      }
    }
  }
}

void CheckBracketNesting(std::string_view text, const std::string& file, std::string_view open,
                         std::string_view close, int max_depth) {
  int depth = 0;
  int line = 1;
  bool quoted = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\n') ++line;
    if (quoted) {
      if (c == '\\') {
        ++i;
      } else if (c == '"') {
        quoted = false;
      }
      continue;
    }
    if (c == '"') {
      quoted = true;
    } else if (open.find(c) != std::string_view::npos) {
      if (++depth > max_depth) TooDeep(file, line, max_depth);
    } else if (close.find(c) != std::string_view::npos && depth > 0) {
      --depth;
    }
  }
}

}  // namespace kitchensim
