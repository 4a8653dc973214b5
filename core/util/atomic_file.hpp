// SPDX-License-Identifier: MIT
// Write a whole file so that a crash leaves either the old file or the new one, never a torn one:
// write to a temporary name in the same folder, flush, rename over the target.
#pragma once
#include <string>

namespace demcheck {
void write_file_atomically(const std::string& path, const std::string& content);
}
