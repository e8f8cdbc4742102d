#pragma once
// Helpers for the C3D tests: loading the shared sample files and comparing captures.
#include <cstddef>
#include <filesystem>
#include <span>
#include <string>

#include <papilio/core/capture.hpp>
#include <papilio/io/c3d.hpp>

namespace papilio::test {

std::string read_binary(const std::filesystem::path& path);
inline std::span<const std::byte> byte_span(const std::string& bytes) {
  return std::as_bytes(std::span<const char>(bytes.data(), bytes.size()));
}

// Parses ../shared/data/c3d/<relative>; throws std::runtime_error with the parse error.
Capture load_c3d(const std::string& relative, io::C3dInfo* info = nullptr);

// Missing samples over all markers.
std::size_t total_missing(const Capture& capture);

// Largest coordinate difference (mm) over samples present in both; +infinity when the shapes,
// names or missing patterns differ.
double max_position_difference(const Capture& a, const Capture& b);

}  // namespace papilio::test
