#pragma once
// A small stand-in for C++23 std::expected<T, Error> (g++ 12 lacks it at C++20).
#include <cassert>
#include <utility>
#include <variant>

#include <papilio/core/error.hpp>

namespace papilio {

// Holds a T or an Error; `return value;` and `return bad_data("...");` both convert to it.
template <class T>
class [[nodiscard]] Expected {
 public:
  Expected(T value) : m_state(std::move(value)) {}
  Expected(Error error) : m_state(std::move(error)) {}

  bool has_value() const { return m_state.index() == 0; }
  explicit operator bool() const { return has_value(); }

  T& value() & { assert(has_value()); return std::get<0>(m_state); }
  const T& value() const& { assert(has_value()); return std::get<0>(m_state); }
  T&& value() && { assert(has_value()); return std::get<0>(std::move(m_state)); }
  T& operator*() & { return value(); }
  const T& operator*() const& { return value(); }
  T&& operator*() && { return std::move(*this).value(); }
  T* operator->() { return &value(); }
  const T* operator->() const { return &value(); }

  const Error& error() const { assert(!has_value()); return std::get<1>(m_state); }

 private:
  std::variant<T, Error> m_state;
};

// Expected<void>: success or an Error.
template <>
class [[nodiscard]] Expected<void> {
 public:
  Expected() = default;
  Expected(Error error) : m_error(std::move(error)), m_has_error(true) {}
  bool has_value() const { return !m_has_error; }
  explicit operator bool() const { return has_value(); }
  const Error& error() const { assert(m_has_error); return m_error; }

 private:
  Error m_error;
  bool m_has_error = false;
};

using Status = Expected<void>;

}  // namespace papilio

// Propagates an error from an Expected expression: PAPILIO_TRY(auto x, read(...));
#define PAPILIO_CONCAT_INNER(a, b) a##b
#define PAPILIO_CONCAT(a, b) PAPILIO_CONCAT_INNER(a, b)
#define PAPILIO_TRY(decl, expr) PAPILIO_TRY_IMPL(PAPILIO_CONCAT(papilio_try_, __LINE__), decl, expr)
#define PAPILIO_TRY_IMPL(tmp, decl, expr)          \
  auto tmp = (expr);                               \
  if (!tmp) return tmp.error();                    \
  decl = std::move(*tmp)
#define PAPILIO_CHECK(expr)                        \
  do {                                             \
    if (auto papilio_status = (expr); !papilio_status) return papilio_status.error(); \
  } while (false)
