// Exceptions thrown by hvg for bad input. Every message says what was wrong and where.
#pragma once

#include <stdexcept>
#include <string>

#include "hvg/util/cxx_standard.h"

namespace hvg {

/// Base class of every error hvg throws for bad input.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A file that could not be read or parsed. what() is "file:line: message" (line 0: whole file).
class ParseError : public Error {
 public:
  /// The error at line of file (0: the whole file).
  ParseError(std::string file, int line, const std::string& message)
      : Error(file + (line > 0 ? ":" + std::to_string(line) : std::string()) + ": " + message),
        file_(std::move(file)),
        line_(line) {}
  /// The file at fault.
  const std::string& file() const { return file_; }
  /// The line at fault (0: the whole file).
  int line() const { return line_; }

 private:
  std::string file_;
  int line_;
};

}  // namespace hvg
