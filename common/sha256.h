#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace kitchensim {

/// SHA-256 (FIPS 180-4) of bytes, as 64 lowercase hex digits: what `sha256sum` prints, so that
/// a user can check a content hash in run.json without kitchensim.
std::string Sha256Hex(std::string_view bytes);

/// SHA-256 of a file's content. @throws InputError when it cannot be read.
std::string Sha256HexOfFile(const std::filesystem::path& path);

}  // namespace kitchensim
