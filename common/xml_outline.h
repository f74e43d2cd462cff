#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace kitchensim::internal {

/// One element of an XML document: its name, attributes, and the line its start tag is on.
struct XmlElement {
  std::string name;
  std::vector<std::pair<std::string, std::string>> attributes;  ///< in document order, decoded
  int line = 0;                                                 ///< 1-based
  int parent = -1;                                              ///< element index, -1 for the root
  std::vector<int> children;                                    ///< element indices

  /// The value of attribute `key`, or nullopt when the element does not have it.
  std::optional<std::string> Attribute(std::string_view key) const;
};

/// The element skeleton of an XML document with line numbers (no text content).
///
/// urdfdom parses URDF but reports neither lines nor which element it rejected, so this scan
/// runs first: it finds malformed XML with the line of the fault, and it lets every later error
/// (unknown link, missing inertial, missing mesh) name the line of the element at fault. It is
/// not a general XML parser: no DTDs, no namespaces, only the five predefined entities.
class XmlOutline {
 public:
  /// Scans `text` (the content of `file`).
  /// @throws InputError with `file` and the line of the first malformed construct (unterminated
  ///         comment or tag, mismatched or unclosed element, a second root element) or of the
  ///         first element nested deeper than limits::kMaxNesting.
  static XmlOutline Scan(std::string_view text, const std::string& file);

  const std::vector<XmlElement>& elements() const { return elements_; }
  /// The root element's index (0); the scan guarantees there is one.
  int root() const { return 0; }
  /// Indices of the children of `parent` named `name`, in document order.
  std::vector<int> ChildrenNamed(int parent, std::string_view name) const;
  /// The first child of `parent` named `name`, or -1.
  int FirstChildNamed(int parent, std::string_view name) const;

 private:
  std::vector<XmlElement> elements_;
};

}  // namespace kitchensim::internal
