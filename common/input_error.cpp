#include "common/input_error.h"

#include <utility>

namespace kitchensim {
namespace {

std::string Format(const std::string& file, int line, const std::string& key,
                   const std::string& message) {
  // appended piece by piece: GCC 12 warns falsely (-Wrestrict) on `":" + std::to_string(line)`
  // at -O2 and above
  std::string text = file.empty() ? std::string("<input>") : file;
  if (line > 0) text.append(":").append(std::to_string(line));
  text.append(": ");
  if (!key.empty()) text.append(key).append(": ");
  return text.append(message);
}

}  // namespace

InputError::InputError(std::string file, int line, std::string key, std::string message)
    : std::runtime_error(Format(file, line, key, message)),
      file_(std::move(file)),
      line_(line),
      key_(std::move(key)),
      message_(std::move(message)) {}

}  // namespace kitchensim
