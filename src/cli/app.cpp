#include "cli/app.hpp"

namespace rotkit::cli {

int main(int, char**) {
  return 0;
}

}  // namespace rotkit::cli
