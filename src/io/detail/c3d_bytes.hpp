#pragma once
// Bounds-checked, processor-aware access to the bytes of a C3D file, and the little-endian
// encoders the writer uses. Never installed; used by src/io/c3d_*.cpp only.
//
// C3D stores 16-bit integers and 32-bit floats in the byte order and float format of the
// processor named in byte 4 of the parameter section (C3D User Guide, "Parameter header"):
// 84 Intel (little-endian IEEE), 85 DEC (little-endian words, VAX F_floating), 86 MIPS/SGI
// (big-endian IEEE).
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace papilio::io::detail {

enum class Processor : std::uint8_t { intel = 84, dec = 85, mips = 86 };

std::string_view to_string(Processor processor);  // "intel", "dec", "mips"

// Size of one C3D block in bytes.
inline constexpr std::size_t k_block_bytes = 512;

// Decodes a VAX F_floating value from its four bytes as stored in a DEC C3D file (two
// little-endian 16-bit words, the word with sign and exponent first). Exponent 0 is zero
// (sign clear) or a reserved operand (sign set, returned as NaN).
float vax_to_float(std::uint8_t b0, std::uint8_t b1, std::uint8_t b2, std::uint8_t b3);

// Read-only view of a file's bytes. Every accessor returns std::nullopt (never reads) when any
// byte of the value lies outside the buffer, so callers can check each access.
class C3dBytes {
 public:
  C3dBytes(std::span<const std::byte> bytes, Processor processor)
      : m_bytes(bytes), m_processor(processor) {}

  std::size_t size() const { return m_bytes.size(); }
  Processor processor() const { return m_processor; }
  // True when [offset, offset + n) lies inside the buffer (overflow-safe).
  bool has(std::size_t offset, std::size_t n) const {
    return offset <= m_bytes.size() && n <= m_bytes.size() - offset;
  }

  std::optional<std::uint8_t> u8(std::size_t offset) const;
  std::optional<std::int8_t> i8(std::size_t offset) const;
  std::optional<std::uint16_t> u16(std::size_t offset) const;
  std::optional<std::int16_t> i16(std::size_t offset) const;
  std::optional<float> f32(std::size_t offset) const;
  // `n` raw characters (no trimming).
  std::optional<std::string> text(std::size_t offset, std::size_t n) const;
  // The raw bytes [offset, offset + n), or an empty span when out of range.
  std::span<const std::byte> raw(std::size_t offset, std::size_t n) const;

 private:
  std::uint8_t at(std::size_t offset) const { return std::uint8_t(m_bytes[offset]); }

  std::span<const std::byte> m_bytes;
  Processor m_processor;
};

// Little-endian (Intel) encoders appending to `out`.
void put_u8(std::string& out, std::uint8_t value);
void put_i16(std::string& out, std::int16_t value);
void put_u16(std::string& out, std::uint16_t value);
void put_f32(std::string& out, float value);
// Overwrites two bytes at `offset` with a little-endian 16-bit value.
void patch_u16(std::string& out, std::size_t offset, std::uint16_t value);

// Trims spaces, NULs and other ASCII control characters from both ends.
std::string trim_c3d(std::string_view text);

}  // namespace papilio::io::detail
