#include "output/json_file.hpp"

#include <cmath>

#include "output/atomic_file.hpp"

namespace hygear::output {

void write_json_atomic(const std::string& path, const nlohmann::json& value) {
  // dump() throws for text that is not UTF-8 before anything is written.
  write_text_atomic(path, value.dump(2) + '\n');
}

nlohmann::json json_number(double v) {
  if (!std::isfinite(v)) return nullptr;
  return v;
}

}  // namespace hygear::output
