#include "core/log.hpp"

#include <cstdio>
#include <iostream>

#include "core/text.hpp"

namespace hygear::log {

namespace {
bool g_quiet = false;
}

void set_quiet(bool q) {
  g_quiet = q;
}
bool quiet() {
  return g_quiet;
}
void info(const std::string& message) {
  if (g_quiet) return;
  std::fflush(stdout);
  std::cout.flush();
  std::cerr << printable(message) << std::endl;
}
void warn(const std::string& message) {
  std::cerr << "warning: " << printable(message) << '\n';
}

}  // namespace hygear::log
