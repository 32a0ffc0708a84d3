#include "cli/app.hpp"

int main(int argc, char** argv) {
  return rotkit::cli::main(argc, argv);
}
