#include "io/detail/c3d_bytes.hpp"

#include <bit>
#include <cmath>
#include <cstring>
#include <limits>

namespace papilio::io::detail {

std::string_view to_string(Processor processor) {
  switch (processor) {
    case Processor::intel: return "intel";
    case Processor::dec: return "dec";
    case Processor::mips: return "mips";
  }
  return "unknown";
}

float vax_to_float(std::uint8_t b0, std::uint8_t b1, std::uint8_t b2, std::uint8_t b3) {
  const std::uint32_t high = std::uint32_t(b0) | (std::uint32_t(b1) << 8);  // sign, exponent, fraction 22..16
  const std::uint32_t low = std::uint32_t(b2) | (std::uint32_t(b3) << 8);   // fraction 15..0
  const bool negative = (high & 0x8000u) != 0;
  const int exponent = int((high >> 7) & 0xffu);
  const std::uint32_t fraction = ((high & 0x7fu) << 16) | low;
  if (exponent == 0) return negative ? std::numeric_limits<float>::quiet_NaN() : 0.0f;
  // VAX F: 0.1fff... x 2^(e-128) = (1 + f / 2^23) x 2^(e-129); computed in double so that the
  // largest exponents (which IEEE float would call infinite after a plain word swap) stay finite.
  const double magnitude = std::ldexp(1.0 + double(fraction) / 8388608.0, exponent - 129);
  return float(negative ? -magnitude : magnitude);
}

std::optional<std::uint8_t> C3dBytes::u8(std::size_t offset) const {
  if (!has(offset, 1)) return std::nullopt;
  return at(offset);
}

std::optional<std::int8_t> C3dBytes::i8(std::size_t offset) const {
  if (!has(offset, 1)) return std::nullopt;
  return std::int8_t(at(offset));
}

std::optional<std::uint16_t> C3dBytes::u16(std::size_t offset) const {
  if (!has(offset, 2)) return std::nullopt;
  const std::uint16_t first = at(offset), second = at(offset + 1);
  if (m_processor == Processor::mips) return std::uint16_t((first << 8) | second);
  return std::uint16_t(first | (second << 8));
}

std::optional<std::int16_t> C3dBytes::i16(std::size_t offset) const {
  auto value = u16(offset);
  if (!value) return std::nullopt;
  return std::bit_cast<std::int16_t>(*value);
}

std::optional<float> C3dBytes::f32(std::size_t offset) const {
  if (!has(offset, 4)) return std::nullopt;
  const std::uint8_t b0 = at(offset), b1 = at(offset + 1), b2 = at(offset + 2), b3 = at(offset + 3);
  if (m_processor == Processor::dec) return vax_to_float(b0, b1, b2, b3);
  std::uint32_t bits = 0;
  if (m_processor == Processor::mips)
    bits = (std::uint32_t(b0) << 24) | (std::uint32_t(b1) << 16) | (std::uint32_t(b2) << 8) | b3;
  else
    bits = std::uint32_t(b0) | (std::uint32_t(b1) << 8) | (std::uint32_t(b2) << 16) | (std::uint32_t(b3) << 24);
  return std::bit_cast<float>(bits);
}

std::optional<std::string> C3dBytes::text(std::size_t offset, std::size_t n) const {
  if (!has(offset, n)) return std::nullopt;
  return std::string(reinterpret_cast<const char*>(m_bytes.data() + offset), n);
}

std::span<const std::byte> C3dBytes::raw(std::size_t offset, std::size_t n) const {
  if (!has(offset, n)) return {};
  return m_bytes.subspan(offset, n);
}

void put_u8(std::string& out, std::uint8_t value) { out.push_back(char(value)); }

void put_u16(std::string& out, std::uint16_t value) {
  out.push_back(char(value & 0xffu));
  out.push_back(char(value >> 8));
}

void put_i16(std::string& out, std::int16_t value) { put_u16(out, std::bit_cast<std::uint16_t>(value)); }

void put_f32(std::string& out, float value) {
  const auto bits = std::bit_cast<std::uint32_t>(value);
  for (int shift = 0; shift < 32; shift += 8) out.push_back(char((bits >> shift) & 0xffu));
}

void patch_u16(std::string& out, std::size_t offset, std::uint16_t value) {
  out[offset] = char(value & 0xffu);
  out[offset + 1] = char(value >> 8);
}

std::string trim_c3d(std::string_view text) {
  auto is_blank = [](char c) { return std::uint8_t(c) <= 0x20 || c == 0x7f; };
  std::size_t first = 0, last = text.size();
  while (first < last && is_blank(text[first])) ++first;
  while (last > first && is_blank(text[last - 1])) --last;
  return std::string(text.substr(first, last - first));
}

}  // namespace papilio::io::detail
