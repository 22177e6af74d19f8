#include "io/toml_reader.hpp"

namespace psim {

toml::table parse_toml(const std::string& text, const std::string& file) {
  try {
    return toml::parse(text, file);
  } catch (const toml::parse_error& e) {
    throw InputError(diagnostic_at(file, e.source(), std::string(e.description())));
  }
}

}  // namespace psim
