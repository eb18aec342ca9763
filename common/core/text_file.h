#pragma once
/// A whole file as text: the one way TerrLab reads a file at once (configuration, CSV tables, external
/// navigation logs, openssl's output, /proc entries); each caller says in its own words what a missing
/// file means.
#include <filesystem>
#include <optional>
#include <string>

namespace terrlab {

/// The file's bytes, or nothing when it cannot be opened.
std::optional<std::string> read_text_file(const std::filesystem::path& file);

}  // namespace terrlab
