// SPDX-License-Identifier: MIT
// InputError: an error in a user's input file (scene YAML, dump file, ...), located by file,
// 1-based line and column, and the key path inside the document. Generic and header-only, so any
// reader can throw it. Callers that catch it at the top level should exit with
// InputError::exit_code (2).
#pragma once

#include <stdexcept>
#include <string>
#include <utility>

namespace demcheck {

class InputError : public std::runtime_error {
 public:
  /// Process exit code for a rejected input file.
  static constexpr int exit_code = 2;

  /// `line`/`column` are 1-based; 0 means unknown. `key_path` may be empty (e.g. a syntax error).
  InputError(std::string file, int line, int column, std::string key_path, std::string message)
      : std::runtime_error(format(file, line, column, key_path, message)),
        file_(std::move(file)),
        line_(line),
        column_(column),
        key_path_(std::move(key_path)),
        message_(std::move(message)) {}

  const std::string& file() const noexcept { return file_; }
  int line() const noexcept { return line_; }
  int column() const noexcept { return column_; }
  const std::string& key_path() const noexcept { return key_path_; }
  /// The bare message, without the location prefix that what() carries.
  const std::string& message() const noexcept { return message_; }

  /// "file:line:column: key.path: message". Unknown parts are left out: no ":column" when the
  /// column is 0, no ":line:column" when the line is 0, no "key.path: " when the path is empty.
  static std::string format(const std::string& file, int line, int column,
                            const std::string& key_path, const std::string& message) {
    std::string out = file;
    if (line > 0) {
      out += ':' + std::to_string(line);
      if (column > 0) out += ':' + std::to_string(column);
    }
    if (!out.empty()) out += ": ";
    if (!key_path.empty()) out += key_path + ": ";
    out += message;
    return out;
  }

 private:
  std::string file_;
  int line_;
  int column_;
  std::string key_path_;
  std::string message_;
};

}  // namespace demcheck
