#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace kitchensim {

/// A small streaming JSON writer with deterministic output (keys in the order written, numbers
/// in shortest round-trip form), for run.json and sweep.json.
class JsonWriter {
 public:
  JsonWriter& BeginObject();
  JsonWriter& EndObject();
  JsonWriter& BeginArray();
  JsonWriter& EndArray();
  JsonWriter& Key(std::string_view key);
  JsonWriter& String(std::string_view value);
  JsonWriter& Number(double value);
  JsonWriter& Integer(long long value);
  JsonWriter& Bool(bool value);
  JsonWriter& Null();

  /// The document, ending in a newline.
  std::string str() const { return text_ + "\n"; }

 private:
  void BeforeValue();
  void Quote(std::string_view value);
  void Indent();

  std::string text_;
  std::vector<bool> first_;  ///< per open container: no element written yet
  bool after_key_ = false;
};

}  // namespace kitchensim
