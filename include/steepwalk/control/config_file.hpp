// Loading a configuration file: the from_yaml_file() of ControllerConfig and of the C ABI's sw_create config.
#pragma once

#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

namespace steepwalk::control {

/// parse(the text of the file at path). @throws std::invalid_argument "<who>: cannot read file '<path>'" if the
/// file cannot be read; an std::invalid_argument from parse is re-thrown with " (in <path>)" appended.
template <class Parse>
auto parse_config_file(const std::string& path, const char* who, Parse&& parse) {
  std::ifstream f(path);
  if (!f) throw std::invalid_argument(std::string(who) + ": cannot read file '" + path + "'");
  std::stringstream ss;
  ss << f.rdbuf();
  try {
    return parse(ss.str());
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string(e.what()) + " (in " + path + ")");
  }
}

}  // namespace steepwalk::control
