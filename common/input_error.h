#pragma once

#include <stdexcept>
#include <string>

namespace kitchensim {

/// An error in a file or argument the user wrote: what the user must fix, and where.
/// The CLI prints `what()` as `file:line: key: message` and exits with code 2.
class InputError : public std::runtime_error {
 public:
  /// @param file the file the input came from (or a pseudo-name such as "<command line>").
  /// @param line 1-based line number, or 0 when unknown.
  /// @param key dotted key path inside the file (for example `nodes.counter.body.mass`), may be
  ///        empty.
  /// @param message what was expected and what was found.
  InputError(std::string file, int line, std::string key, std::string message);

  const std::string& file() const { return file_; }
  int line() const { return line_; }
  const std::string& key() const { return key_; }
  const std::string& message() const { return message_; }

 private:
  std::string file_;
  int line_;
  std::string key_;
  std::string message_;
};

}  // namespace kitchensim
