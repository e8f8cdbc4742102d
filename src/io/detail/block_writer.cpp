#include "io/detail/block_writer.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <exception>
#include <string>
#include <thread>
#include <vector>

#include <fmt/format.h>

#include <papilio/core/parallel.hpp>

namespace papilio::io::detail {

Status write_blocks(std::size_t n_frames, std::size_t frames_per_block, const FormatBlock& format,
                    const ChunkSink& sink) {
  frames_per_block = std::max<std::size_t>(frames_per_block, 1);
  const std::size_t n_blocks = (n_frames + frames_per_block - 1) / frames_per_block;
  const std::size_t n_threads =
      std::clamp<std::size_t>(thread_count(0), 1, std::min<std::size_t>(8, std::max<std::size_t>(n_blocks, 1)));
  // Two sets of buffers: while one round's blocks go to the sink (on `writer`), the next round is
  // formatted into the other set. The sink is still called once at a time, in frame order.
  std::array<std::vector<std::string>, 2> sets{std::vector<std::string>(n_threads), std::vector<std::string>(n_threads)};
  Status written;
  std::jthread writer;
  for (std::size_t round = 0, r = 0; round < n_blocks; round += n_threads, ++r) {
    std::vector<std::string>& buffers = sets[r % 2];
    const std::size_t count = std::min(n_threads, n_blocks - round);
    auto run = [&](std::size_t i) {
      const std::size_t first = (round + i) * frames_per_block;
      buffers[i].clear();
      format(first, std::min(n_frames, first + frames_per_block), buffers[i]);
    };
    {
      std::vector<std::jthread> workers;
      for (std::size_t i = 1; i < count; ++i) workers.emplace_back(run, i);
      run(0);
    }  // joins the formatters
    if (writer.joinable()) writer.join();
    PAPILIO_CHECK(written);
    writer = std::jthread([&sink, &written, &buffers, count] {
      try {
        for (std::size_t i = 0; i < count && written; ++i) written = sink(buffers[i]);
      } catch (const std::exception& e) {  // an exception must not cross the thread's boundary
        written = io_error(std::string("writing: ") + e.what());
      }
    });
  }
  if (writer.joinable()) writer.join();
  return written;
}

namespace {

// fmt's Dragonbox (the shortest decimal that reads back bit-identical) is twice as fast as
// libstdc++'s to_chars here (26 vs 67 ns per double, the digits included). It is fmt's internal
// API, so it is used only with the fmt versions it was checked against (Debian 12 has 9.1);
// another version falls back to std::to_chars, which gives the same round trip.
constexpr char k_digit_pairs[] =
    "00010203040506070809101112131415161718192021222324252627282930313233343536373839"
    "40414243444546474849505152535455565758596061626364656667686970717273747576777879"
    "8081828384858687888990919293949596979899";

// Digits of `v` (> 0) right-aligned ending at `end`; returns the first digit.
char* write_digits_backward(std::uint64_t v, char* end) {
  while (v >= 100) {
    const std::size_t pair = std::size_t(v % 100) * 2;
    v /= 100;
    *--end = k_digit_pairs[pair + 1];
    *--end = k_digit_pairs[pair];
  }
  if (v >= 10) {
    *--end = k_digit_pairs[v * 2 + 1];
    *--end = k_digit_pairs[v * 2];
  } else {
    *--end = char('0' + v);
  }
  return end;
}

constexpr std::array<double, 10> k_powers_of_ten = {1, 10, 100, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9};
constexpr double k_fixed_limit = 1e12;  // |value| * 10^decimals stays far below 2^63

// `value` rounded to `decimals` decimals (|value| < k_fixed_limit).
char* write_fixed(char* out, double value, int decimals) {
  const double scaled = std::round(std::abs(value) * k_powers_of_ten[std::size_t(decimals)]);
  auto units = std::uint64_t(scaled);
  if (std::signbit(value) && units != 0) *out++ = '-';
  char digits[32];
  char* const end = digits + sizeof digits;
  char* first = write_digits_backward(units, end);
  while (end - first <= decimals) *--first = '0';  // at least one digit before the point
  const char* const point = end - decimals;
  out = std::copy(static_cast<const char*>(first), point, out);
  if (decimals == 0) return out;
  *out++ = '.';
  return std::copy(point, static_cast<const char*>(end), out);
}

#if FMT_VERSION >= 90000 && FMT_VERSION < 100000
#define PAPILIO_HAVE_DRAGONBOX 1

// significand * 10^exponent as fixed notation when its leading digit is within 10^-5 .. 10^16,
// else d.ddde[+-]XX.
char* write_decimal(char* out, std::uint64_t significand, int exponent) {
  char digits[24];
  const char* const end = digits + sizeof digits;
  const char* const first = write_digits_backward(significand, digits + sizeof digits);
  const int n = int(end - first);
  const int lead = n - 1 + exponent;  // decimal exponent of the leading digit
  if (lead >= -5 && lead < 17) {
    if (exponent >= 0) {
      out = std::copy(first, end, out);
      return std::fill_n(out, exponent, '0');
    }
    const int point = n + exponent;  // digits before the point
    if (point > 0) {
      out = std::copy(first, first + point, out);
      *out++ = '.';
      return std::copy(first + point, end, out);
    }
    *out++ = '0';
    *out++ = '.';
    out = std::fill_n(out, -point, '0');
    return std::copy(first, end, out);
  }
  *out++ = *first;
  if (n > 1) {
    *out++ = '.';
    out = std::copy(first + 1, end, out);
  }
  *out++ = 'e';
  *out++ = lead < 0 ? '-' : '+';
  if (lead > -10 && lead < 10) *out++ = '0';  // two exponent digits at least, as printf and to_chars
  return std::to_chars(out, out + 4, lead < 0 ? -lead : lead).ptr;
}
#endif

}  // namespace

char* write_shortest(char* out, double value, std::string_view nan_text) {
  if (std::isnan(value)) return std::copy(nan_text.begin(), nan_text.end(), out);
#ifdef PAPILIO_HAVE_DRAGONBOX
  if (std::isfinite(value) && value != 0.0) {
    if (std::signbit(value)) *out++ = '-';
    const auto decimal = fmt::detail::dragonbox::to_decimal(std::abs(value));
    return write_decimal(out, decimal.significand, decimal.exponent);
  }
#endif
  return std::to_chars(out, out + 32, value).ptr;
}

char* write_shortest(char* out, float value, std::string_view nan_text) {
  if (std::isnan(value)) return std::copy(nan_text.begin(), nan_text.end(), out);
  return std::to_chars(out, out + 32, value).ptr;
}

char* write_number(char* out, double value, const NumberFormat& format, std::string_view nan_text) {
  if (format.exact || !(std::abs(value) < k_fixed_limit)) return write_shortest(out, value, nan_text);
  return write_fixed(out, value, format.decimals);
}

char* write_number(char* out, float value, const NumberFormat& format, std::string_view nan_text) {
  if (format.exact || !(std::abs(value) < float(k_fixed_limit))) return write_shortest(out, value, nan_text);
  return write_fixed(out, double(value), format.decimals);
}

}  // namespace papilio::io::detail
