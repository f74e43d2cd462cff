#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>

namespace kitchensim {

/// Limits on input files, checked before a third-party parser (yaml-cpp, TinyXML via urdfdom,
/// fuzzylite, assimp, OpenCV, libsndfile) sees the input. Most of those parsers recurse once per
/// nesting level, so a file nested a few ten thousand levels deep overflows the stack inside
/// them; and a parser given a multi-gigabyte file builds a tree of several times its size.
/// The limits are far above anything kitchensim's own files need (the deepest shipped YAML nests
/// 14 levels; the largest text input is 40 KiB).
namespace limits {
inline constexpr std::size_t kMaxTextBytes = 16u << 20;     ///< YAML, URDF, FLL/FIS/FCL, CSV
inline constexpr std::size_t kMaxMeshBytes = 256u << 20;    ///< one mesh file
inline constexpr std::size_t kMaxAudioBytes = 1024u << 20;  ///< one WAV file
inline constexpr int kMaxNesting = 100;                     ///< lists, maps, elements, brackets
}  // namespace limits

/// Reads a whole file that the user gave as input.
/// @param what names the kind of file in messages ("scene", "URDF", ...).
/// @throws InputError `file: ...` when it does not exist, is a folder, cannot be read, or holds
///         more than `max_bytes` (checked before reading).
std::string ReadInputFile(const std::filesystem::path& path, std::size_t max_bytes,
                          std::string_view what);

/// @throws InputError `file: size: ...` when `text` is longer than `max_bytes`.
void CheckInputSize(std::string_view text, const std::string& file, std::size_t max_bytes,
                    std::string_view what);

/// Text formats (YAML, XML, JSON, OBJ) never hold a NUL byte, and some parsers mis-measure a
/// buffer that does (OpenCV's in-memory FileStorage, assimp's OBJ reader).
/// @throws InputError `file:line: ...` at the first NUL byte, naming `what` ("calibration").
void CheckNoNulByte(std::string_view text, const std::string& file, std::string_view what);

/// The nesting depth of YAML text as yaml-cpp's recursive parser will meet it: block
/// collections by indentation, compact "- - x" sequences, and flow [ ] { } brackets (outside
/// quoted scalars and comments). An overestimate at worst, never an underestimate.
/// @throws InputError `file:line: nesting: ...` at the first line deeper than `max_depth`.
void CheckYamlNesting(std::string_view text, const std::string& file,
                      int max_depth = limits::kMaxNesting);

/// The nesting of brackets `open`/`close` (e.g. "[{" and "]}" for JSON, "(" and ")" for rule
/// expressions), outside "double-quoted" strings.
/// @throws InputError `file:line: nesting: ...` where the depth first passes `max_depth`.
void CheckBracketNesting(std::string_view text, const std::string& file, std::string_view open,
                         std::string_view close, int max_depth = limits::kMaxNesting);

}  // namespace kitchensim
