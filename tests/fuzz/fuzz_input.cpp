#include "fuzz_input.hpp"

#include <cstdio>
#include <cstdlib>

namespace helix::fuzz {

void broken(const std::string& what) {
  std::fprintf(stderr, "invariant broken: %s\n", what.c_str());
  std::abort();
}

}  // namespace helix::fuzz
