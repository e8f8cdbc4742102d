#pragma once
// The C3D parameter section: parsing it into a table of GROUP:NAME parameters with typed
// accessors, and building one for the writer (C3D User Guide, "Group format", "Parameter format").
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "io/detail/c3d_bytes.hpp"

namespace papilio::io::detail {

// One parameter as stored: type -1 char, 1 byte, 2 int16, 4 float; dims in FORTRAN order (the
// first changes fastest); data in the file's byte order, decoded on access.
struct C3dParameter {
  std::string group;  // upper case; "?<id>" when no group record carries its id
  std::string name;   // upper case
  int type = 0;
  std::vector<std::size_t> dims;
  std::vector<std::byte> data;
  std::string description;

  std::size_t element_count() const;
};

class C3dParameters {
 public:
  C3dParameters() = default;
  C3dParameters(Processor processor, std::vector<C3dParameter> parameters)
      : m_processor(processor), m_parameters(std::move(parameters)) {}

  std::size_t size() const { return m_parameters.size(); }
  bool empty() const { return m_parameters.empty(); }
  const std::vector<C3dParameter>& all() const { return m_parameters; }
  bool has_group(std::string_view group) const;
  // Names are matched case-insensitively. Nullptr when absent.
  const C3dParameter* find(std::string_view group, std::string_view name) const;

  // Every element as a number: int16 signed, byte unsigned, float as is; empty for char data.
  std::vector<double> numbers(std::string_view group, std::string_view name) const;
  // Element `index` as a number, if present.
  std::optional<double> number(std::string_view group, std::string_view name, std::size_t index = 0) const;
  // A non-negative count: int16 read unsigned (C3D counts go to 65535), a float rounded; nullopt
  // when absent, negative or not finite.
  std::optional<std::uint32_t> count(std::string_view group, std::string_view name, std::size_t index = 0) const;
  // Char data as strings of dims[0] characters each, trimmed; a 0- or 1-dim char parameter is one string.
  std::vector<std::string> strings(std::string_view group, std::string_view name) const;
  // NAME, NAME2, NAME3, ... concatenated (POINT:LABELS / LABELS2, C3D "Additional POINT parameters").
  std::vector<std::string> string_list(std::string_view group, std::string_view name) const;

 private:
  std::optional<double> element(const C3dParameter& p, std::size_t index) const;

  Processor m_processor = Processor::intel;
  std::vector<C3dParameter> m_parameters;
};

// Parses the parameter records that start 4 bytes into the section at `section_offset`, following
// each record's offset to the next. Stops at a zero name length, a zero offset or `section_end`
// (where the data section starts); a record that runs past the buffer, or whose offset points
// backwards or beyond `section_end`, ends the parse with a warning (the records before it are kept).
// Never reads outside `bytes`.
C3dParameters parse_parameters(const C3dBytes& bytes, std::size_t section_offset, std::size_t section_end,
                               std::vector<std::string>& warnings);

// Builds an Intel parameter section: groups and parameters in the order added, the last record's
// offset 0, padded with zeros to whole 512-byte blocks.
class C3dParameterWriter {
 public:
  void add_group(int id, const std::string& name, const std::string& description);
  void add_int(int group_id, const std::string& name, const std::string& description,
               const std::vector<std::int16_t>& values, std::vector<std::size_t> dims);
  void add_float(int group_id, const std::string& name, const std::string& description,
                 const std::vector<float>& values, std::vector<std::size_t> dims);
  // A [width, n] char array (width = longest string, at least 1), or [width] for one string when `scalar`.
  void add_strings(int group_id, const std::string& name, const std::string& description,
                   const std::vector<std::string>& values, bool scalar = false);

  // Section bytes including the 4-byte parameter header (processor Intel).
  std::string section() const;
  std::size_t n_blocks() const { return (section_size() + k_block_bytes - 1) / k_block_bytes; }

 private:
  std::size_t section_size() const;
  void add_record(std::string record) { m_records.push_back(std::move(record)); }

  std::vector<std::string> m_records;  // each record without its next-offset patched
};

}  // namespace papilio::io::detail
