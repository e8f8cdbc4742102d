#pragma once
// Errors as values: every operation on user input returns Expected<T> (see expected.hpp) holding
// either its result or an Error whose message names the file, line or frame and what was wrong.
#include <string>
#include <utility>

namespace papilio {

// What kind of failure; the CLI maps these to exit codes (bad_data and io -> 1, usage -> 2).
enum class ErrorCode {
  bad_data,  // the input parsed but its content is wrong (columns, numbers, rate, all-missing marker)
  io,        // a file could not be opened, read or written
  usage,     // an option or argument combination is invalid
};

struct Error {
  ErrorCode code = ErrorCode::bad_data;
  std::string message;  // one line, e.g. "flight.txt: line 12: expected 9 columns, found 8"
};

inline Error bad_data(std::string message) { return {ErrorCode::bad_data, std::move(message)}; }
inline Error io_error(std::string message) { return {ErrorCode::io, std::move(message)}; }
inline Error usage_error(std::string message) { return {ErrorCode::usage, std::move(message)}; }

// Exit status for an error code: 1 for bad data or I/O, 2 for bad usage.
inline int exit_code(ErrorCode code) { return code == ErrorCode::usage ? 2 : 1; }

}  // namespace papilio
