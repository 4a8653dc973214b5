// SPDX-License-Identifier: MIT
#pragma once
#include <string>

namespace demcheck {
int cmd_verify(const std::string& filter, const std::string& json_path, bool list_only);
}
